// Dear ImGui 1.86 on the viewer's swapchain: context, GLFW + Vulkan backends, and the overlay render pass
// (LOAD_OP_LOAD over the scene, COLOR_ATTACHMENT_OPTIMAL -> PRESENT_SRC_KHR) with one framebuffer per
// swapchain image. 1.86's Vulkan backend needs a VkRenderPass (no dynamic rendering).
#pragma once

#include <vector>

#include "viewer/glfw_window.h"
#include "vk/context.h"
#include "vk/swapchain.h"
#include "vk/unique.h"

namespace lampa::viewer {

class ImGuiLayer {
public:
    // Events are forwarded by the caller (onKey etc. below), so the window's callbacks stay the viewer's.
    ImGuiLayer(const vk::Context& ctx, const Window& window, const vk::Swapchain& swapchain);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void newFrame();
    // Records the overlay pass on swapchain image `index` (already COLOR_ATTACHMENT_OPTIMAL); leaves it
    // PRESENT_SRC_KHR. Call ImGui::Render() first. Rebuilds framebuffers after a swapchain recreate.
    void record(VkCommandBuffer cmd, uint32_t index);
    // A fingerprint of what ImGui::Render() produced (every draw list's vertices, indices and commands): equal
    // fingerprints draw equal panels, so a frame whose fingerprint and scene did not change need not be drawn.
    static uint64_t drawDataFingerprint();

    bool wantsMouse() const;
    bool wantsKeyboard() const;

    // Event forwarding to the GLFW backend.
    void onKey(int key, int scancode, int action, int mods);
    void onChar(unsigned c);
    void onMouseButton(int button, int action, int mods);
    void onScroll(double dx, double dy);
    void onFocus(bool focused);
    void onCursorEnter(bool entered);

private:
    void init(const Window& window, const vk::Swapchain& swapchain);
    void shutdown();
    void uploadFonts();
    void rebuildFramebuffers();

    const vk::Context& ctx_;
    const Window& window_;
    const vk::Swapchain& swapchain_;
    vk::UniqueDescriptorPool pool_;
    vk::UniqueRenderPass renderPass_;
    std::vector<vk::UniqueFramebuffer> framebuffers_;
    uint64_t generation_ = 0;
    bool contextCreated_ = false, glfwInit_ = false, vulkanInit_ = false;
};

}  // namespace lampa::viewer
