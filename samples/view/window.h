#pragma once
// The GLFW window glint-view draws into. Construction fails with NoDisplayError when
// there is no window system to open it on (no DISPLAY, glfwInit failing, no Vulkan
// surface support), so main can point to the headless samples instead.
#include "core/error.h"

#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace glint::view {

class NoDisplayError : public Error {
public:
    using Error::Error;
};

class Window {
public:
    Window(uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    // Framebuffer size in pixels; 0x0 while minimised.
    VkExtent2D framebufferSize() const;
    // Blocks until the framebuffer has a size again (a minimised window draws nothing).
    void waitWhileMinimised() const;
    // True once after the framebuffer was resized.
    bool takeResized();

    // Instance extensions the surface needs (VK_KHR_surface + the platform's).
    static std::vector<const char*> requiredInstanceExtensions();
    VkSurfaceKHR createSurface(VkInstance instance) const;

private:
    GLFWwindow* window_ = nullptr;
    bool resized_ = false;
};

} // namespace glint::view
