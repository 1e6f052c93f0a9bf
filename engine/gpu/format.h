#pragma once
// Facts about the formats glint uses, as plain data (no Vulkan calls), shared by the
// graph compiler's validation, image creation and readback.
#include <cstdint>
#include <string_view>
#include <vulkan/vulkan.h>

namespace glint::gpu {

struct FormatInfo {
    std::string_view name;
    uint32_t bytesPerTexel = 0;
    uint32_t channels = 0;
    bool depth = false;
    bool stencil = false;
    bool storageCapable = false; // usable as a storage image on every Vulkan 1.3 device
};

// Throws glint::Error for formats glint does not know.
const FormatInfo& formatInfo(VkFormat format);
bool isDepthFormat(VkFormat format);
VkImageAspectFlags aspectFlags(VkFormat format);

} // namespace glint::gpu
