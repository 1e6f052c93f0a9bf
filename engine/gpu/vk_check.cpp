#include "gpu/vk_check.h"

#include "core/error.h"

#include <string>

namespace glint::gpu {

std::string_view resultName(VkResult result) {
    switch (result) {
#define GLINT_RESULT(name)                                                                                   \
    case name:                                                                                               \
        return #name;
        GLINT_RESULT(VK_SUCCESS)
        GLINT_RESULT(VK_NOT_READY)
        GLINT_RESULT(VK_TIMEOUT)
        GLINT_RESULT(VK_INCOMPLETE)
        GLINT_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        GLINT_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        GLINT_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        GLINT_RESULT(VK_ERROR_DEVICE_LOST)
        GLINT_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        GLINT_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        GLINT_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        GLINT_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        GLINT_RESULT(VK_ERROR_FRAGMENTED_POOL)
        GLINT_RESULT(VK_ERROR_UNKNOWN)
        GLINT_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef GLINT_RESULT
    default:
        return "VK_RESULT_UNKNOWN";
    }
}

void check(VkResult result, std::string_view what) {
    if (result == VK_SUCCESS)
        return;
    throw Error(std::string(what) + " failed: " + std::string(resultName(result)) + " (" +
                std::to_string(static_cast<int>(result)) + ")");
}

} // namespace glint::gpu
