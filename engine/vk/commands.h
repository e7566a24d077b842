// The ONE owner of command recording and queue submission (after Filament's VulkanCommands and
// Vulkan-Hpp's oneTimeSubmit): a command pool, one primary command buffer and the fence of its last
// submit. At most one submit is in flight: begin() waits for it, so the buffer and everything it read
// (per-draw constants, staging memory, readback) are free again. Used by the offscreen target, the
// texture uploads, the window target (per frame) and the viewer's ImGui font upload.
#pragma once

#include <string>

#include "vk/context.h"
#include "vk/unique.h"

namespace lampa::vk {

// Semaphores a submit waits on and signals (the window target's acquire and present).
struct SubmitSync {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags waitStage = 0;
    VkSemaphore signal = VK_NULL_HANDLE;
};

class Commands {
public:
    // `purpose` names the user in error messages ("offscreen", "textures", ...).
    Commands(const Context& ctx, std::string purpose);
    ~Commands();  // waits for a pending submit: its pool must not go while the device reads it
    Commands(const Commands&) = delete;
    Commands& operator=(const Commands&) = delete;

    // Waits for the previous submit, then resets and begins the command buffer (one-time submit).
    VkCommandBuffer begin();
    // Ends the command buffer and submits it with `sync`; the fence marks its end.
    void submit(const SubmitSync& sync = {});
    // Waits until the last submit has finished (no-op when none is pending).
    void wait();

    // begin, `record(cmd)`, submit, wait: one-time work such as uploads.
    template <typename Record>
    void runOnce(Record&& record) {
        record(begin());
        submit();
        wait();
    }

private:
    void check(VkResult r, const char* call) const;

    const Context& ctx_;
    std::string purpose_;
    UniqueCommandPool pool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    UniqueFence fence_;
    bool pending_ = false;
};

}  // namespace lampa::vk
