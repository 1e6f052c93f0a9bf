#pragma once
// A host renderer's own Vulkan objects, which a non-owning gpu::Context runs glint on.
// Vulkan cannot be asked later which features and extensions a device was created with,
// so the host passes what it gave vkCreateDevice; glint checks each requirement and names
// every one that is missing.
#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

struct HostDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    uint32_t queueIndex = 0; // glint records for (and execute() submits to) this queue
    // VkApplicationInfo::apiVersion the instance was created with.
    uint32_t instanceApiVersion = VK_API_VERSION_1_0;
    // VkDeviceCreateInfo::pNext as given to vkCreateDevice: glint looks for
    // VkPhysicalDeviceVulkan13Features or the per-feature structs in the chain.
    const void* enabledFeatures = nullptr;
    std::vector<std::string> enabledExtensions;
};

// What the check looks at, as plain data (unit-tested without a device).
struct HostDeviceFacts {
    uint32_t deviceApiVersion = 0;
    uint32_t instanceApiVersion = 0;
    bool dynamicRendering = false;
    bool synchronization2 = false;
    bool maintenance4 = false;
    std::vector<std::string> enabledExtensions;
    uint32_t queueFamilyCount = 0;
    uint32_t queueFamily = 0;
    VkQueueFlags queueFlags = 0;
    uint32_t queueCount = 0;
    uint32_t queueIndex = 0;
    uint32_t timestampValidBits = 0;
};

// Every feature, extension and queue property glint needs that `facts` lacks, one
// sentence each; empty when the device is usable.
std::vector<std::string> missingRequirements(const HostDeviceFacts& facts);

// Reads the facts of a host device (the enabled-feature chain and the physical device).
HostDeviceFacts queryHostDeviceFacts(const HostDevice& host);

} // namespace glint::gpu
