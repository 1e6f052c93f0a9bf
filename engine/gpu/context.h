#pragma once
// The Vulkan 1.3 device glint runs on. By default glint's own headless device: instance,
// physical device, logical device, one queue, the validation messenger, the memory
// allocator and a few shared samplers; no window system is touched, so it runs on
// lavapipe in CI and on any GPU without a display. Or, non-owning, a host renderer's
// instance/device/queue (HostDevice): glint then creates only its allocator, samplers,
// a command pool and a fence, and destroys only those.
#include "gpu/host_device.h"
#include "gpu/memory.h"
#include "gpu/validation_log.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

namespace glint::gpu {

struct ContextOptions {
    // nullopt: GLINT_VALIDATION=0/1 if set, else on in debug builds and off in release.
    std::optional<bool> validation;
    // When validation is on and the Khronos layer is missing: throw (tests) or warn and go on.
    bool requireValidationLayer = false;
    // Substring of the device name; empty: GLINT_DEVICE if set, else the best device.
    std::string deviceFilter;
};

enum class SamplerKind { NearestClamp, LinearClamp, LinearRepeat };

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    // Non-owning: runs on the host's objects (host_context.cpp). Throws glint::Error
    // naming every missing feature, extension or queue property.
    explicit Context(const HostDevice& host);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    std::string deviceName() const { return properties_.deviceName; }
    // e.g. "Mesa 22.3.6 (LLVM 15.0.6)" or "NVIDIA 550.54": benchmarks print it with every figure.
    const std::string& driverDescription() const { return driverDescription_; }
    // False for a Context over a HostDevice: the host owns instance, device and queue.
    bool ownsDevice() const { return ownsDevice_; }
    bool isCpuDevice() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }

    bool validationEnabled() const { return validationEnabled_; }
    ValidationLog& validationLog() { return validationLog_; }
    MemoryAllocator& allocator() { return *allocator_; }
    VkSampler sampler(SamplerKind kind) const { return samplers_[static_cast<int>(kind)]; }

    // Records commands into a one-time command buffer, submits it and waits for the queue.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

private:
    void createInstance(bool validation, bool requireLayer);
    void pickPhysicalDevice(const std::string& filter);
    void createDevice();
    void createSamplers();
    void createCommandObjects();
    void readDeviceProperties();
    void destroy();

    ValidationLog validationLog_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    std::string driverDescription_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkSampler samplers_[3]{};
    bool validationEnabled_ = false;
    bool ownsDevice_ = true;
    std::unique_ptr<MemoryAllocator> allocator_;
};

} // namespace glint::gpu
