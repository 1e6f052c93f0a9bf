#include "gpu/debug_name.h"

#include "gpu/context.h"

#include <string>

namespace glint::gpu {

void setDebugName(Context& context, VkObjectType type, uint64_t handle, std::string_view name) {
    if (!context.validationEnabled() || name.empty())
        return;
    static thread_local VkInstance cachedInstance = VK_NULL_HANDLE;
    static thread_local PFN_vkSetDebugUtilsObjectNameEXT fn = nullptr;
    if (cachedInstance != context.instance()) {
        cachedInstance = context.instance();
        fn = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(context.instance(), "vkSetDebugUtilsObjectNameEXT"));
    }
    if (!fn)
        return;
    const std::string owned(name);
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = owned.c_str();
    fn(context.device(), &info);
}

} // namespace glint::gpu
