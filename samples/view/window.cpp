#include "window.h"

#include "gpu/vk_check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <cstdlib>

namespace glint::view {
namespace {

std::string lastGlfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "no reason given";
}

} // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        throw NoDisplayError("no display: neither DISPLAY nor WAYLAND_DISPLAY is set");
    if (!glfwInit())
        throw NoDisplayError("no display: glfwInit failed (" + lastGlfwError() + ")");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw NoDisplayError("no display: GLFW finds no Vulkan loader with surface support");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API); // Vulkan draws, not OpenGL
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ =
        glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string reason = lastGlfwError();
        glfwTerminate();
        throw NoDisplayError("no display: the window could not be created (" + reason + ")");
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
        static_cast<Window*>(glfwGetWindowUserPointer(w))->resized_ = true;
    });
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}

VkExtent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

void Window::waitWhileMinimised() const {
    for (VkExtent2D size = framebufferSize(); (size.width == 0 || size.height == 0) && !shouldClose();
         size = framebufferSize())
        glfwWaitEvents();
}

bool Window::takeResized() {
    const bool r = resized_;
    resized_ = false;
    return r;
}

std::vector<const char*> Window::requiredInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names)
        throw NoDisplayError("no display: GLFW reports no Vulkan surface extensions (" + lastGlfwError() +
                             ")");
    return {names, names + count};
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
    if (r != VK_SUCCESS)
        throw NoDisplayError("no display: glfwCreateWindowSurface failed (" +
                             std::string(gpu::resultName(r)) + ")");
    return surface;
}

} // namespace glint::view
