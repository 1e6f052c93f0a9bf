#include "core/error.h"
#include "gpu/device_selection.h"

#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

using namespace glint::gpu;

namespace {

DeviceCandidate usable(std::string name, DeviceKind kind) {
    return {std::move(name), kind, VK_API_VERSION_1_3, true, true, true, true};
}

std::string errorOf(const std::vector<DeviceCandidate>& c, const std::string& filter) {
    try {
        selectDevice(c, filter);
    } catch (const glint::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(DeviceSelection, PrefersDiscreteThenIntegratedOverCpu) {
    std::vector<DeviceCandidate> c{usable("llvmpipe", DeviceKind::Cpu),
                                   usable("Intel UHD", DeviceKind::Integrated),
                                   usable("NVIDIA H100", DeviceKind::Discrete)};
    EXPECT_EQ(selectDevice(c, ""), 2u);
    c.pop_back();
    EXPECT_EQ(selectDevice(c, ""), 1u);
    c.pop_back();
    EXPECT_EQ(selectDevice(c, ""), 0u);
}

TEST(DeviceSelection, FilterIsCaseInsensitiveSubstring) {
    std::vector<DeviceCandidate> c{usable("llvmpipe (LLVM 15)", DeviceKind::Cpu),
                                   usable("NVIDIA H100", DeviceKind::Discrete)};
    EXPECT_EQ(selectDevice(c, "LLVMPIPE"), 0u);
    EXPECT_EQ(selectDevice(c, "h100"), 1u);
}

TEST(DeviceSelection, ErrorListsEveryDeviceAndWhyItWasRejected) {
    DeviceCandidate old = usable("Old GPU", DeviceKind::Discrete);
    old.apiVersion = VK_API_VERSION_1_1;
    old.dynamicRendering = false;
    DeviceCandidate noPush = usable("No Push", DeviceKind::Integrated);
    noPush.pushDescriptor = false;
    const std::string message = errorOf({old, noPush}, "");
    EXPECT_NE(message.find("Old GPU (discrete): Vulkan 1.3 not supported, no dynamicRendering"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("No Push (integrated): no VK_KHR_push_descriptor"), std::string::npos) << message;
}

TEST(DeviceSelection, FilterWithoutMatchNamesTheFilter) {
    const std::string message = errorOf({usable("llvmpipe", DeviceKind::Cpu)}, "radeon");
    EXPECT_NE(message.find("matches 'radeon'"), std::string::npos) << message;
    EXPECT_NE(message.find("llvmpipe (cpu): name does not match the filter"), std::string::npos) << message;
}

TEST(DeviceSelection, NoDevicesSaysSo) {
    EXPECT_NE(errorOf({}, "").find("no devices found"), std::string::npos);
}
