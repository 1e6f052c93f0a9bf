// The swapchain's format and present-mode choices: plain data, unit-tested.
#include "core/error.h"
#include "swapchain.h"

#include <algorithm>
#include <string>

namespace glint::view {

VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& offered) {
    // The composite pass writes 8-bit sRGB; a blit to an 8-bit sRGB swapchain keeps the
    // encoded values (it converts RGBA <-> BGRA), so the window shows the PNG's pixels.
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
        for (const VkSurfaceFormatKHR& f : offered)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
                return f;
    std::string list;
    for (const VkSurfaceFormatKHR& f : offered)
        list += std::string(list.empty() ? "" : ", ") + std::to_string(f.format);
    throw Error("swapchain: the surface offers no B8G8R8A8_SRGB or R8G8B8A8_SRGB format (VkFormat values "
                "offered: " +
                list + ")");
}

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, VkPresentModeKHR wanted) {
    // FIFO is the one mode every surface must support.
    return std::find(offered.begin(), offered.end(), wanted) != offered.end() ? wanted
                                                                              : VK_PRESENT_MODE_FIFO_KHR;
}

const char* presentModeName(VkPresentModeKHR mode) {
    switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR:
        return "fifo";
    case VK_PRESENT_MODE_MAILBOX_KHR:
        return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
        return "immediate";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
        return "fifo-relaxed";
    default:
        return "other";
    }
}

} // namespace glint::view
