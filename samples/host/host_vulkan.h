#pragma once
// glint-host's own Vulkan: an instance (with the Khronos layer and synchronization
// validation when asked), a physical device, a logical device with one graphics+compute
// queue, and what glint needs to run on them (gpu::HostDevice). glint adds nothing here:
// this is the part every renderer already has.
#include "gpu/host_device.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vulkan/vulkan.h>

namespace glint::host {

class HostVulkan {
public:
    explicit HostVulkan(bool validation);
    ~HostVulkan();
    HostVulkan(const HostVulkan&) = delete;
    HostVulkan& operator=(const HostVulkan&) = delete;

    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const std::string& deviceName() const { return deviceName_; }

    // The device as glint's non-owning gpu::Context takes it: handles, queue, and the
    // features and extensions vkCreateDevice was given.
    gpu::HostDevice glintDevice() const;

    // Records `record` into a command buffer, submits it and waits: one-time set-up only.
    void submitOnce(const std::function<void(VkCommandBuffer)>& record) const;

    // Warnings and errors the validation layer reported (each is also printed).
    std::size_t validationMessages() const { return messages_; }

private:
    void createInstance();
    void pickPhysicalDevice();
    void createDevice();
    void destroy();

    bool validation_;
    std::atomic<std::size_t> messages_{0};
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    std::string deviceName_;
    uint32_t queueFamily_ = 0;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkPhysicalDeviceVulkan13Features features13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
};

// Throws glint::Error naming the call when `result` is not VK_SUCCESS.
void vkCheck(VkResult result, const char* call);

} // namespace glint::host
