#pragma once
#include <string_view>
#include <vulkan/vulkan.h>

namespace glint::gpu {

std::string_view resultName(VkResult result);

// Throws glint::Error("<what> failed: VK_ERROR_...") when result is not VK_SUCCESS.
void check(VkResult result, std::string_view what);

} // namespace glint::gpu
