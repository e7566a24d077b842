#include "viewer/imgui_layer.h"

#include <cstring>
#include <filesystem>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "vk/check.h"
#include "vk/commands.h"

namespace lampa::viewer {
namespace {

void checkImGuiVk(VkResult r) {
    if (r != VK_SUCCESS) vk::check(r, "Dear ImGui Vulkan backend");
}

// 64-bit FNV-1a over whole words where it can (the panels' draw data is a few hundred KiB a frame).
struct Fingerprint {
    uint64_t h = 0xcbf29ce484222325ull;
    void word(uint64_t w) { h = (h ^ w) * 0x100000001b3ull; }
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const uint8_t*>(data);
        size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            uint64_t w;
            std::memcpy(&w, p + i, 8);
            word(w);
        }
        for (; i < n; ++i) word(p[i]);
        word(n);
    }
};

}  // namespace

ImGuiLayer::ImGuiLayer(const vk::Context& ctx, const Window& window, const vk::Swapchain& swapchain)
    : ctx_(ctx), window_(window), swapchain_(swapchain) {
    VkDevice dev = ctx.device();
    // The backend needs one combined image sampler (the font); a few spare.
    VkDescriptorPoolSize size{.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .descriptorCount = 4};
    VkDescriptorPoolCreateInfo dpci{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                    .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                    .maxSets = 4,
                                    .poolSizeCount = 1,
                                    .pPoolSizes = &size};
    pool_ = vk::createUnique<vk::UniqueDescriptorPool>(dev, vkCreateDescriptorPool, dpci, "vkCreateDescriptorPool (ImGui)");

    // Drawn over the scene: keep its pixels, hand the image to the presentation engine.
    VkAttachmentDescription color{.format = swapchain.format(),
                                  .samples = VK_SAMPLE_COUNT_1_BIT,
                                  .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                  .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                  .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                  .initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                  .finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
    VkAttachmentReference ref{.attachment = 0, .layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                 .colorAttachmentCount = 1,
                                 .pColorAttachments = &ref};
    // The scene's colour writes (dynamic rendering, same command buffer) come before the overlay's load.
    VkSubpassDependency dep{.srcSubpass = VK_SUBPASS_EXTERNAL,
                            .dstSubpass = 0,
                            .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                            .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                            .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                            .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    VkRenderPassCreateInfo rpci{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                .attachmentCount = 1,
                                .pAttachments = &color,
                                .subpassCount = 1,
                                .pSubpasses = &subpass,
                                .dependencyCount = 1,
                                .pDependencies = &dep};
    renderPass_ = vk::createUnique<vk::UniqueRenderPass>(dev, vkCreateRenderPass, rpci, "vkCreateRenderPass (ImGui)");

    try {
        init(window, swapchain);
    } catch (...) {
        shutdown();
        throw;
    }
}

void ImGuiLayer::init(const Window& window, const vk::Swapchain& swapchain) {
    VkDevice dev = ctx_.device();
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    contextCreated_ = true;
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // never write imgui.ini into the working directory
    ImGui::StyleColorsDark();
    // Opaque panels with square corners: no scene shows through them anywhere inside their rectangle, so the scene
    // is drawn only outside them (viewer/scene_area.h).
    ImGui::GetStyle().WindowRounding = 0.0f;
    for (ImGuiCol c : {ImGuiCol_WindowBg, ImGuiCol_ChildBg, ImGuiCol_PopupBg, ImGuiCol_TitleBg, ImGuiCol_TitleBgActive,
                       ImGuiCol_TitleBgCollapsed, ImGuiCol_MenuBarBg})
        ImGui::GetStyle().Colors[c].w = 1.0f;
    const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    std::error_code ec;
    if (std::filesystem::is_regular_file(kFont, ec)) io.Fonts->AddFontFromFileTTF(kFont, 15.0f);

    if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), false)) throw DeviceError("view: ImGui GLFW backend init failed");
    glfwInit_ = true;
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = ctx_.instance();
    info.PhysicalDevice = ctx_.physicalDevice();
    info.Device = dev;
    info.QueueFamily = ctx_.queueFamily();
    info.Queue = ctx_.queue();
    info.DescriptorPool = pool_;
    info.MinImageCount = swapchain.minImageCount();
    // With one frame in flight the backend's per-frame buffer ring may have any length >= 1.
    info.ImageCount = info.MinImageCount;
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = &checkImGuiVk;
    if (!ImGui_ImplVulkan_Init(&info, renderPass_)) throw DeviceError("view: ImGui Vulkan backend init failed");
    vulkanInit_ = true;
    uploadFonts();
}

ImGuiLayer::~ImGuiLayer() { shutdown(); }

void ImGuiLayer::shutdown() {
    vkDeviceWaitIdle(ctx_.device());
    if (vulkanInit_) ImGui_ImplVulkan_Shutdown();
    if (glfwInit_) ImGui_ImplGlfw_Shutdown();
    if (contextCreated_) ImGui::DestroyContext();
    vulkanInit_ = glfwInit_ = contextCreated_ = false;
}

void ImGuiLayer::uploadFonts() {
    vk::Commands once(ctx_, "ImGui fonts");
    once.runOnce([](VkCommandBuffer cmd) {
        if (!ImGui_ImplVulkan_CreateFontsTexture(cmd)) throw DeviceError("view: ImGui font upload failed");
    });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

void ImGuiLayer::rebuildFramebuffers() {
    framebuffers_.clear();
    VkDevice dev = ctx_.device();
    const VkExtent2D e = swapchain_.extent();
    for (uint32_t i = 0; i < swapchain_.imageCount(); ++i) {
        VkImageView view = swapchain_.view(i);
        VkFramebufferCreateInfo fci{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                    .renderPass = renderPass_,
                                    .attachmentCount = 1,
                                    .pAttachments = &view,
                                    .width = e.width,
                                    .height = e.height,
                                    .layers = 1};
        framebuffers_.push_back(
            vk::createUnique<vk::UniqueFramebuffer>(dev, vkCreateFramebuffer, fci, "vkCreateFramebuffer (ImGui)"));
    }
    generation_ = swapchain_.generation();
}

void ImGuiLayer::newFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::record(VkCommandBuffer cmd, uint32_t index) {
    if (generation_ != swapchain_.generation() || framebuffers_.size() != swapchain_.imageCount()) rebuildFramebuffers();
    VkRenderPassBeginInfo rbi{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                              .renderPass = renderPass_,
                              .framebuffer = framebuffers_[index],
                              .renderArea = {{0, 0}, swapchain_.extent()}};
    vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
}

uint64_t ImGuiLayer::drawDataFingerprint() {
    const ImDrawData* d = ImGui::GetDrawData();
    Fingerprint f;
    if (!d || !d->Valid) return f.h;
    f.bytes(&d->DisplayPos, sizeof d->DisplayPos);
    f.bytes(&d->DisplaySize, sizeof d->DisplaySize);
    f.bytes(&d->FramebufferScale, sizeof d->FramebufferScale);
    for (int i = 0; i < d->CmdListsCount; ++i) {
        const ImDrawList* list = d->CmdLists[i];
        f.bytes(list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
        f.bytes(list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& c : list->CmdBuffer) {
            f.bytes(&c.ClipRect, sizeof c.ClipRect);
            f.word(uint64_t(reinterpret_cast<uintptr_t>(c.TextureId)));
            f.word(c.VtxOffset);
            f.word(c.IdxOffset);
            f.word(c.ElemCount);
            f.word(c.UserCallback != nullptr);
        }
    }
    return f.h;
}

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void ImGuiLayer::onKey(int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(window_.handle(), key, scancode, action, mods);
}
void ImGuiLayer::onChar(unsigned c) { ImGui_ImplGlfw_CharCallback(window_.handle(), c); }
void ImGuiLayer::onMouseButton(int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(window_.handle(), button, action, mods);
}
void ImGuiLayer::onScroll(double dx, double dy) { ImGui_ImplGlfw_ScrollCallback(window_.handle(), dx, dy); }
void ImGuiLayer::onFocus(bool focused) { ImGui_ImplGlfw_WindowFocusCallback(window_.handle(), focused ? 1 : 0); }
void ImGuiLayer::onCursorEnter(bool entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window_.handle(), entered ? 1 : 0);
}

}  // namespace lampa::viewer
