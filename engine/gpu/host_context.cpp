// The non-owning Context: glint on a host renderer's instance, device and queue.
#include "core/error.h"
#include "core/log.h"
#include "gpu/context.h"

namespace glint::gpu {

Context::Context(const HostDevice& host) {
    ownsDevice_ = false;
    if (!host.instance || !host.physicalDevice || !host.device)
        throw Error("host Vulkan context: HostDevice needs the instance, physical device and device");
    const std::vector<std::string> missing = missingRequirements(queryHostDeviceFacts(host));
    if (!missing.empty()) {
        std::string text = "host Vulkan context: the device cannot run glint:";
        for (const std::string& m : missing)
            text += "\n  - " + m;
        throw Error(text);
    }
    instance_ = host.instance;
    physicalDevice_ = host.physicalDevice;
    device_ = host.device;
    queueFamily_ = host.queueFamily;
    vkGetDeviceQueue(device_, queueFamily_, host.queueIndex, &queue_);
    readDeviceProperties();
    try {
        createCommandObjects();
        allocator_ = std::make_unique<MemoryAllocator>(physicalDevice_, device_);
        createSamplers();
    } catch (...) {
        destroy();
        throw;
    }
    logger()->info("device: {} (host-owned), driver {}", properties_.deviceName, driverDescription_);
}

} // namespace glint::gpu
