#include "gpu/host_device.h"

#include <algorithm>

namespace glint::gpu {
namespace {

std::string versionText(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
}

bool enabled(const std::vector<std::string>& list, const char* name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

} // namespace

std::vector<std::string> missingRequirements(const HostDeviceFacts& f) {
    std::vector<std::string> missing;
    if (f.instanceApiVersion < VK_API_VERSION_1_3)
        missing.push_back("the instance must be created with apiVersion 1.3 (it has " +
                          versionText(f.instanceApiVersion) + ")");
    if (f.deviceApiVersion < VK_API_VERSION_1_3)
        missing.push_back("the device must support Vulkan 1.3 (it supports " +
                          versionText(f.deviceApiVersion) + ")");
    if (!f.dynamicRendering)
        missing.push_back("feature dynamicRendering (VkPhysicalDeviceVulkan13Features) is not enabled");
    if (!f.synchronization2)
        missing.push_back("feature synchronization2 (VkPhysicalDeviceVulkan13Features) is not enabled");
    if (!f.maintenance4)
        missing.push_back("feature maintenance4 (VkPhysicalDeviceVulkan13Features) is not enabled");
    if (!enabled(f.enabledExtensions, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME))
        missing.push_back(std::string("device extension ") + VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME +
                          " is not enabled");
    if (f.queueFamily >= f.queueFamilyCount) {
        missing.push_back("queue family " + std::to_string(f.queueFamily) +
                          " does not exist (the device has " + std::to_string(f.queueFamilyCount) + ")");
        return missing;
    }
    const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((f.queueFlags & need) != need)
        missing.push_back("queue family " + std::to_string(f.queueFamily) +
                          " must support graphics and compute");
    if (f.timestampValidBits == 0)
        missing.push_back("queue family " + std::to_string(f.queueFamily) + " has no timestamp support");
    if (f.queueIndex >= f.queueCount)
        missing.push_back("queue index " + std::to_string(f.queueIndex) + " is out of range (family " +
                          std::to_string(f.queueFamily) + " has " + std::to_string(f.queueCount) +
                          " queues)");
    return missing;
}

HostDeviceFacts queryHostDeviceFacts(const HostDevice& host) {
    HostDeviceFacts f;
    f.instanceApiVersion = host.instanceApiVersion;
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(host.physicalDevice, &props);
    f.deviceApiVersion = props.apiVersion;
    f.enabledExtensions = host.enabledExtensions;
    for (auto* s = static_cast<const VkBaseInStructure*>(host.enabledFeatures); s; s = s->pNext) {
        switch (s->sType) {
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES: {
            auto* v = reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(s);
            f.dynamicRendering |= v->dynamicRendering == VK_TRUE;
            f.synchronization2 |= v->synchronization2 == VK_TRUE;
            f.maintenance4 |= v->maintenance4 == VK_TRUE;
            break;
        }
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES:
            f.dynamicRendering |=
                reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(s)->dynamicRendering ==
                VK_TRUE;
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES:
            f.synchronization2 |=
                reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(s)->synchronization2 ==
                VK_TRUE;
            break;
        case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES:
            f.maintenance4 |=
                reinterpret_cast<const VkPhysicalDeviceMaintenance4Features*>(s)->maintenance4 == VK_TRUE;
            break;
        default:
            break;
        }
    }
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &count, families.data());
    f.queueFamilyCount = count;
    f.queueFamily = host.queueFamily;
    f.queueIndex = host.queueIndex;
    if (host.queueFamily < count) {
        f.queueFlags = families[host.queueFamily].queueFlags;
        f.queueCount = families[host.queueFamily].queueCount;
        f.timestampValidBits = families[host.queueFamily].timestampValidBits;
    }
    return f;
}

} // namespace glint::gpu
