#pragma once
// Formats of the targets passes exchange. SSR reads scene color, depth and normal+mask
// in these formats whichever pipeline made them.
#include <vulkan/vulkan.h>

namespace glint::passes {

constexpr VkFormat kSceneColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT; // linear HDR
constexpr VkFormat kNormalMaskFormat =
    VK_FORMAT_R16G16B16A16_SFLOAT; // world normal xyz, smoothness w for SSR
// Shading's environment specular weight (rgb) and roughness (a), for SSR's composite.
constexpr VkFormat kSpecularFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT; // clip-space depth in [0,1]
constexpr VkFormat kAlbedoFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kMaterialFormat = VK_FORMAT_R8G8B8A8_UNORM; // metallic, roughness
constexpr VkFormat kOutputFormat = VK_FORMAT_R8G8B8A8_SRGB;    // what Composite writes and PNGs hold

} // namespace glint::passes
