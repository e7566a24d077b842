// GLFW as owned values: the library (glfwInit / glfwTerminate) and one window without a GL context.
// Window events go to a WindowEvents object through the window's user pointer (no global state).
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace lampa::viewer {

class WindowEvents {
public:
    virtual ~WindowEvents() = default;
    virtual void onKey(int key, int scancode, int action, int mods) = 0;
    virtual void onChar(unsigned codepoint) = 0;
    virtual void onMouseButton(int button, int action, int mods) = 0;
    virtual void onCursor(double x, double y) = 0;
    virtual void onScroll(double dx, double dy) = 0;
    virtual void onFramebufferSize(int width, int height) = 0;
    virtual void onFocus(bool focused) = 0;
    virtual void onCursorEnter(bool entered) = 0;
    // The window system lost the window's pixels (exposed after being covered): present a frame again.
    virtual void onRefresh() = 0;
};

// glfwInit. Throws UsageError (exit code 2) when there is no display, naming the reason GLFW gives (and
// that DISPLAY is not set, when `displayNamed` says the environment names none: the CLI reads it).
class GlfwLibrary {
public:
    explicit GlfwLibrary(bool displayNamed);
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
    // The instance extensions a surface needs (VK_KHR_surface + the platform one).
    std::vector<const char*> requiredInstanceExtensions() const;
};

class Window {
public:
    Window(const GlfwLibrary&, int width, int height, const std::string& title, WindowEvents& events);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    VkSurfaceKHR createSurface(VkInstance instance) const;  // the caller owns the result
    VkExtent2D framebufferSize() const;
    bool shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
    void requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
    void setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
    void setSize(int width, int height) { glfwSetWindowSize(window_, width, height); }

private:
    GLFWwindow* window_ = nullptr;
};

// The last GLFW error as text ("" when none).
std::string glfwErrorText();

}  // namespace lampa::viewer
