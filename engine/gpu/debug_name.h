#pragma once
#include <cstdint>
#include <string_view>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;

// Names a Vulkan object so validation messages say "scene-color" instead of a handle.
// A no-op when validation (and so VK_EXT_debug_utils) is off.
void setDebugName(Context& context, VkObjectType type, uint64_t handle, std::string_view name);

} // namespace glint::gpu
