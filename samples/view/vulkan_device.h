#pragma once
// glint-view's own Vulkan objects, created the way a host renderer would: an instance
// with the window system's surface extensions (and the Khronos layer with synchronization
// validation when validation is on), the window's surface, a device that can present
// and has everything glint needs, and a non-owning gpu::Context over them.
#include "gpu/context.h"
#include "gpu/validation_log.h"
#include "window.h"

#include <memory>
#include <string>
#include <vector>

namespace glint::view {

class VulkanDevice {
public:
    // deviceFilter: substring of the device name ("" : GLINT_DEVICE if set, else the best).
    VulkanDevice(const Window& window, const std::string& deviceFilter);
    ~VulkanDevice();
    VulkanDevice(const VulkanDevice&) = delete;
    VulkanDevice& operator=(const VulkanDevice&) = delete;

    gpu::Context& context() { return *context_; }
    VkInstance instance() const { return instance_; }
    VkSurfaceKHR surface() const { return surface_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }

    bool validationEnabled() const { return validation_; }
    // What the layer said (warnings and errors are also logged as they come).
    gpu::ValidationLog& validationLog() { return validationLog_; }

private:
    void createInstance();
    void pickPhysicalDevice(const std::string& filter);
    void createDevice();
    void destroy();

    gpu::ValidationLog validationLog_;
    bool validation_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    std::unique_ptr<gpu::Context> context_;
};

} // namespace glint::view
