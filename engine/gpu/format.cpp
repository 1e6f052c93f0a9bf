#include "gpu/format.h"

#include "core/error.h"

#include <string>

namespace glint::gpu {

const FormatInfo& formatInfo(VkFormat format) {
    static const FormatInfo r8{"R8_UNORM", 1, 1, false, false, true};
    static const FormatInfo rgba8{"R8G8B8A8_UNORM", 4, 4, false, false, true};
    static const FormatInfo rgba8srgb{"R8G8B8A8_SRGB", 4, 4, false, false, false};
    static const FormatInfo bgra8{"B8G8R8A8_UNORM", 4, 4, false, false, false};
    // The usual swapchain format (glint-view imports swapchain images).
    static const FormatInfo bgra8srgb{"B8G8R8A8_SRGB", 4, 4, false, false, false};
    static const FormatInfo r16f{"R16_SFLOAT", 2, 1, false, false, true};
    static const FormatInfo rg16f{"R16G16_SFLOAT", 4, 2, false, false, true};
    static const FormatInfo rgba16f{"R16G16B16A16_SFLOAT", 8, 4, false, false, true};
    static const FormatInfo r32f{"R32_SFLOAT", 4, 1, false, false, true};
    static const FormatInfo rg32f{"R32G32_SFLOAT", 8, 2, false, false, true};
    static const FormatInfo rgba32f{"R32G32B32A32_SFLOAT", 16, 4, false, false, true};
    static const FormatInfo r32u{"R32_UINT", 4, 1, false, false, true};
    static const FormatInfo rgba32u{"R32G32B32A32_UINT", 16, 4, false, false, true};
    static const FormatInfo d32{"D32_SFLOAT", 4, 1, true, false, false};
    static const FormatInfo d16{"D16_UNORM", 2, 1, true, false, false};
    static const FormatInfo d24s8{"D24_UNORM_S8_UINT", 4, 2, true, true, false};
    switch (format) {
    case VK_FORMAT_R8_UNORM:
        return r8;
    case VK_FORMAT_R8G8B8A8_UNORM:
        return rgba8;
    case VK_FORMAT_R8G8B8A8_SRGB:
        return rgba8srgb;
    case VK_FORMAT_B8G8R8A8_UNORM:
        return bgra8;
    case VK_FORMAT_B8G8R8A8_SRGB:
        return bgra8srgb;
    case VK_FORMAT_R16_SFLOAT:
        return r16f;
    case VK_FORMAT_R16G16_SFLOAT:
        return rg16f;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return rgba16f;
    case VK_FORMAT_R32_SFLOAT:
        return r32f;
    case VK_FORMAT_R32G32_SFLOAT:
        return rg32f;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        return rgba32f;
    case VK_FORMAT_R32_UINT:
        return r32u;
    case VK_FORMAT_R32G32B32A32_UINT:
        return rgba32u;
    case VK_FORMAT_D32_SFLOAT:
        return d32;
    case VK_FORMAT_D16_UNORM:
        return d16;
    case VK_FORMAT_D24_UNORM_S8_UINT:
        return d24s8;
    default:
        throw Error("glint does not support VkFormat " + std::to_string(static_cast<int>(format)));
    }
}

bool isDepthFormat(VkFormat format) {
    return formatInfo(format).depth;
}

VkImageAspectFlags aspectFlags(VkFormat format) {
    const FormatInfo& info = formatInfo(format);
    if (!info.depth)
        return VK_IMAGE_ASPECT_COLOR_BIT;
    return info.stencil ? (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT)
                        : VK_IMAGE_ASPECT_DEPTH_BIT;
}

} // namespace glint::gpu
