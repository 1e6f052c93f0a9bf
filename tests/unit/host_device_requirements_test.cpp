// The host-device check is plain data in, sentences out: each missing requirement is named.
#include "gpu/host_device.h"

#include <gtest/gtest.h>

using namespace glint::gpu;

namespace {

HostDeviceFacts usable() {
    HostDeviceFacts f;
    f.deviceApiVersion = f.instanceApiVersion = VK_API_VERSION_1_3;
    f.dynamicRendering = f.synchronization2 = f.maintenance4 = true;
    f.enabledExtensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    f.queueFamilyCount = 1;
    f.queueFlags = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    f.queueCount = 1;
    f.timestampValidBits = 64;
    return f;
}

bool mentions(const std::vector<std::string>& lines, const std::string& needle) {
    for (const std::string& l : lines)
        if (l.find(needle) != std::string::npos)
            return true;
    return false;
}

} // namespace

TEST(HostDeviceRequirements, UsableDeviceHasNoneMissing) {
    EXPECT_TRUE(missingRequirements(usable()).empty());
}

TEST(HostDeviceRequirements, NamesEveryMissingFeatureAndExtension) {
    HostDeviceFacts f = usable();
    f.instanceApiVersion = VK_API_VERSION_1_2;
    f.dynamicRendering = f.synchronization2 = f.maintenance4 = false;
    f.enabledExtensions.clear();
    f.timestampValidBits = 0;
    f.queueIndex = 3;
    const auto missing = missingRequirements(f);
    EXPECT_EQ(missing.size(), 7u);
    EXPECT_TRUE(mentions(missing, "apiVersion 1.3 (it has 1.2)"));
    EXPECT_TRUE(mentions(missing, "dynamicRendering"));
    EXPECT_TRUE(mentions(missing, "synchronization2"));
    EXPECT_TRUE(mentions(missing, "maintenance4"));
    EXPECT_TRUE(mentions(missing, "VK_KHR_push_descriptor"));
    EXPECT_TRUE(mentions(missing, "no timestamp support"));
    EXPECT_TRUE(mentions(missing, "queue index 3 is out of range"));
}

TEST(HostDeviceRequirements, RejectsAQueueFamilyWithoutGraphicsOrOutOfRange) {
    HostDeviceFacts f = usable();
    f.queueFlags = VK_QUEUE_COMPUTE_BIT;
    EXPECT_TRUE(mentions(missingRequirements(f), "must support graphics and compute"));
    f.queueFamily = 4;
    EXPECT_TRUE(mentions(missingRequirements(f), "queue family 4 does not exist"));
}
