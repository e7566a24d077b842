// vk::Context owns its instance, debug messenger and device through move-only members: a constructor
// that throws part way (an injected failure after each step, or an instance extension that does not
// exist) must destroy everything it had created. Host allocation callbacks count what the loader, the
// validation layer and the driver allocated for those objects: none may be left once the throw is over.
#include <atomic>
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "test_vulkan.h"
#include "vk/context.h"

namespace lampa::vk {
namespace {

// Counts live host allocations made through VkAllocationCallbacks (each block remembers its size).
class CountingAllocator {
public:
    CountingAllocator() {
        callbacks_.pUserData = this;
        callbacks_.pfnAllocation = &allocate;
        callbacks_.pfnReallocation = &reallocate;
        callbacks_.pfnFree = &release;
    }
    const VkAllocationCallbacks* callbacks() const { return &callbacks_; }
    long live() const { return live_.load(); }
    long total() const { return total_.load(); }

private:
    struct Header {
        void* raw;
        size_t size;
    };
    static void* allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
        auto* self = static_cast<CountingAllocator*>(user);
        if (alignment < alignof(Header)) alignment = alignof(Header);
        auto* raw = static_cast<char*>(std::malloc(size + sizeof(Header) + alignment));
        if (!raw) return nullptr;
        const uintptr_t start = reinterpret_cast<uintptr_t>(raw) + sizeof(Header);
        auto* p = reinterpret_cast<char*>((start + alignment - 1) / alignment * alignment);
        reinterpret_cast<Header*>(p)[-1] = Header{raw, size};
        self->live_.fetch_add(1);
        self->total_.fetch_add(1);
        return p;
    }
    static void release(void* user, void* p) {
        if (!p) return;
        static_cast<CountingAllocator*>(user)->live_.fetch_sub(1);
        std::free(reinterpret_cast<Header*>(p)[-1].raw);
    }
    static void* reallocate(void* user, void* old, size_t size, size_t alignment, VkSystemAllocationScope scope) {
        if (!old) return allocate(user, size, alignment, scope);
        if (size == 0) {
            release(user, old);
            return nullptr;
        }
        void* p = allocate(user, size, alignment, scope);
        if (!p) return nullptr;
        const size_t oldSize = reinterpret_cast<Header*>(old)[-1].size;
        std::memcpy(p, old, oldSize < size ? oldSize : size);
        release(user, old);
        return p;
    }

    VkAllocationCallbacks callbacks_{};
    std::atomic<long> live_{0}, total_{0};
};

TEST(ContextOwnership, CountsWhatAWholeContextAllocatesAndFreesIt) {
    CountingAllocator counter;
    {
        Context ctx(ContextCreateInfo{.validation = test::validationFromEnvironment(), .allocator = counter.callbacks()});
        EXPECT_NE(ctx.device(), VK_NULL_HANDLE);
        EXPECT_GT(counter.live(), 0) << "the allocator saw nothing: the leak checks below would prove nothing";
    }
    EXPECT_EQ(counter.live(), 0);
}

// The counter would see a leak: an instance alive holds allocations until vkDestroyInstance.
TEST(ContextOwnership, CounterSeesAnInstanceLeftAlive) {
    CountingAllocator counter;
    VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .apiVersion = VK_API_VERSION_1_3};
    VkInstanceCreateInfo ici{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, .pApplicationInfo = &app};
    VkInstance instance = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateInstance(&ici, counter.callbacks(), &instance), VK_SUCCESS);
    EXPECT_GT(counter.live(), 0);
    vkDestroyInstance(instance, counter.callbacks());
    EXPECT_EQ(counter.live(), 0);
}

TEST(ContextOwnership, FailureAfterEachStepLeaksNothing) {
    for (ContextStep step : {ContextStep::Instance, ContextStep::Messenger, ContextStep::PhysicalDevice,
                             ContextStep::Device}) {
        SCOPED_TRACE(int(step));
        CountingAllocator counter;
        EXPECT_THROW(Context(ContextCreateInfo{.validation = true, .allocator = counter.callbacks(), .failAfter = step}),
                     DeviceError);
        EXPECT_GT(counter.total(), 0);
        EXPECT_EQ(counter.live(), 0) << "objects left alive by a constructor that threw";
    }
}

TEST(ContextOwnership, ImpossibleInstanceExtensionFailsCleanly) {
    CountingAllocator counter;
    try {
        Context ctx(ContextCreateInfo{.validation = test::validationFromEnvironment(),
                                      .instanceExtensions = {"VK_LAMPA_no_such_extension"},
                                      .allocator = counter.callbacks()});
        FAIL() << "an instance with an unknown extension was created";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("VK_ERROR_EXTENSION_NOT_PRESENT"), std::string::npos) << e.what();
    }
    EXPECT_EQ(counter.live(), 0);
}

}  // namespace
}  // namespace lampa::vk
