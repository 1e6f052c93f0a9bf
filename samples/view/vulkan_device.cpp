#include "vulkan_device.h"

#include "core/log.h"
#include "gpu/device_selection.h"
#include "gpu/vk_check.h"

#include <cstdlib>
#include <cstring>
#include <optional>

namespace glint::view {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// GLINT_VALIDATION=0/1 decides; without it, on in debug builds (as the headless samples).
bool validationWanted() {
    if (const char* v = std::getenv("GLINT_VALIDATION"); v && *v)
        return std::strcmp(v, "0") != 0;
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

bool layerAvailable(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0)
            return true;
    return false;
}

bool hasExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
    for (const auto& e : extensions)
        if (std::strcmp(e.extensionName, name) == 0)
            return true;
    return false;
}

// A queue family that does graphics and compute and can present to the surface: glint
// and the swapchain then share one queue (lavapipe has only one anyway).
std::optional<uint32_t> presentingFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        VkBool32 present = VK_FALSE;
        vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present);
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if (present && (families[i].queueFlags & need) == need && families[i].timestampValidBits > 0)
            return i;
    }
    return std::nullopt;
}

gpu::MessageSeverity toSeverity(VkDebugUtilsMessageSeverityFlagBitsEXT s) {
    if (s & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)
        return gpu::MessageSeverity::Error;
    if (s & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)
        return gpu::MessageSeverity::Warning;
    if (s & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT)
        return gpu::MessageSeverity::Info;
    return gpu::MessageSeverity::Verbose;
}

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    const gpu::MessageSeverity s = toSeverity(severity);
    const char* text = data->pMessage ? data->pMessage : "";
    if (s == gpu::MessageSeverity::Error)
        logger()->error("vulkan: {}", text);
    else if (s == gpu::MessageSeverity::Warning)
        logger()->warn("vulkan: {}", text);
    static_cast<gpu::ValidationLog*>(user)->record(s, data->pMessageIdName ? data->pMessageIdName : "", text);
    return VK_FALSE;
}

} // namespace

VulkanDevice::VulkanDevice(const Window& window, const std::string& deviceFilter) {
    try {
        createInstance();
        surface_ = window.createSurface(instance_);
        std::string filter = deviceFilter;
        if (const char* env = std::getenv("GLINT_DEVICE"); filter.empty() && env)
            filter = env;
        pickPhysicalDevice(filter);
        createDevice();
    } catch (...) {
        destroy();
        throw;
    }
}

VulkanDevice::~VulkanDevice() {
    destroy();
}

void VulkanDevice::destroy() {
    context_.reset(); // glint's objects first: they live on this device
    if (device_)
        vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
    if (surface_)
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
    if (messenger_) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroyMessenger(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_)
        vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

void VulkanDevice::createInstance() {
    validation_ = validationWanted();
    if (validation_ && !layerAvailable(kValidationLayer)) {
        logger()->warn("validation requested but {} is not installed (Debian package "
                       "vulkan-validationlayers); continuing without validation",
                       kValidationLayer);
        validation_ = false;
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "glint-view";
    app.pEngineName = "glint";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions = Window::requiredInstanceExtensions();
    std::vector<const char*> layers;
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onDebugMessage;
    messengerInfo.pUserData = &validationLog_;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (validation_) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        features.pNext = &messengerInfo; // also catches vkCreateInstance's own messages
        info.pNext = &features;
    }
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    gpu::check(vkCreateInstance(&info, nullptr, &instance_), "vkCreateInstance");
    if (validation_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        gpu::check(create(instance_, &messengerInfo, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
}

void VulkanDevice::pickPhysicalDevice(const std::string& filter) {
    uint32_t count = 0;
    gpu::check(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    gpu::check(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");
    std::vector<gpu::DeviceCandidate> candidates;
    bool anyPresents = false;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(d, &props);
        gpu::DeviceCandidate c;
        c.name = props.deviceName;
        c.kind = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? gpu::DeviceKind::Discrete
                 : props.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? gpu::DeviceKind::Integrated
                 : props.deviceType == VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU    ? gpu::DeviceKind::Virtual
                 : props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU            ? gpu::DeviceKind::Cpu
                                                                              : gpu::DeviceKind::Other;
        c.apiVersion = props.apiVersion;
        if (props.apiVersion >= VK_API_VERSION_1_3) {
            VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
            VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
            vkGetPhysicalDeviceFeatures2(d, &f2);
            c.dynamicRendering = f13.dynamicRendering;
            c.synchronization2 = f13.synchronization2;
        }
        c.pushDescriptor = hasExtension(d, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
        const bool presents =
            hasExtension(d, VK_KHR_SWAPCHAIN_EXTENSION_NAME) && presentingFamily(d, surface_).has_value();
        anyPresents |= presents;
        // A device that cannot present to this window is as unusable here as one without
        // a graphics+compute queue; selectDevice then names it among the rejected.
        c.graphicsComputeQueue = presents;
        candidates.push_back(c);
    }
    if (!anyPresents)
        throw NoDisplayError("no display: no Vulkan device can present to the window's surface");
    const std::size_t chosen = gpu::selectDevice(candidates, filter);
    physicalDevice_ = devices[chosen];
    queueFamily_ = *presentingFamily(physicalDevice_, surface_);
}

void VulkanDevice::createDevice() {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    f13.maintenance4 = VK_TRUE;
    const std::vector<const char*> extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME,
                                                 VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f13};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    gpu::check(vkCreateDevice(physicalDevice_, &info, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    gpu::HostDevice host;
    host.instance = instance_;
    host.physicalDevice = physicalDevice_;
    host.device = device_;
    host.queueFamily = queueFamily_;
    host.instanceApiVersion = VK_API_VERSION_1_3;
    host.enabledFeatures = &f13;
    host.enabledExtensions.assign(extensions.begin(), extensions.end());
    context_ = std::make_unique<gpu::Context>(host);
}

} // namespace glint::view
