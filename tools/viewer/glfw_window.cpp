#include "viewer/glfw_window.h"


#include "io/error.h"
#include "vk/check.h"

namespace lampa::viewer {
namespace {

WindowEvents& events(GLFWwindow* w) { return *static_cast<WindowEvents*>(glfwGetWindowUserPointer(w)); }

}  // namespace

std::string glfwErrorText() {
    const char* text = nullptr;
    const int code = glfwGetError(&text);
    if (code == GLFW_NO_ERROR) return "";
    return text ? text : "GLFW error " + std::to_string(code);
}

GlfwLibrary::GlfwLibrary(bool displayNamed) {
    if (glfwInit() != GLFW_TRUE) {
        std::string why = glfwErrorText();
        throw UsageError("view: cannot open a window (" + (why.empty() ? std::string("glfwInit failed") : why) +
                         (displayNamed ? "" : "; DISPLAY is not set") +
                         "). Run it on a desktop, or headless under xvfb-run -a; use lampa render without a display");
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        const std::string why = glfwErrorText();
        glfwTerminate();
        throw DeviceError("view: GLFW finds no Vulkan loader" + (why.empty() ? std::string() : " (" + why + ")"));
    }
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

std::vector<const char*> GlfwLibrary::requiredInstanceExtensions() const {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw DeviceError("view: no Vulkan surface support for this display (" + glfwErrorText() + ")");
    return std::vector<const char*>(names, names + n);
}

Window::Window(const GlfwLibrary&, int width, int height, const std::string& title, WindowEvents& ev) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) throw UsageError("view: cannot create a window (" + glfwErrorText() + ")");
    glfwSetWindowUserPointer(window_, &ev);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int k, int s, int a, int m) { events(w).onKey(k, s, a, m); });
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) { events(w).onChar(c); });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int b, int a, int m) { events(w).onMouseButton(b, a, m); });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { events(w).onCursor(x, y); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double x, double y) { events(w).onScroll(x, y); });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int x, int y) { events(w).onFramebufferSize(x, y); });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int f) { events(w).onFocus(f != 0); });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int e) { events(w).onCursorEnter(e != 0); });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { events(w).onRefresh(); });
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    vk::check(glfwCreateWindowSurface(instance, window_, nullptr, &surface), "glfwCreateWindowSurface");
    return surface;
}

VkExtent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(w > 0 ? w : 0), uint32_t(h > 0 ? h : 0)};
}

}  // namespace lampa::viewer
