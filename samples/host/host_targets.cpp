#include "host_targets.h"

namespace glint::host {

HostTargets::HostTargets(VkPhysicalDevice physicalDevice, VkDevice device, uint32_t width, uint32_t height,
                         VkFormat depthFormat, bool reversed)
    : reversedZ(reversed), device_(device) {
    // SAMPLED: glint's SSR and Hi-Z read them; the usage is declared on import and checked.
    const VkImageUsageFlags target = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    color = createImage(physicalDevice, device, VK_FORMAT_R16G16B16A16_SFLOAT, width, height, target);
    specular = createImage(physicalDevice, device, VK_FORMAT_R16G16B16A16_SFLOAT, width, height, target);
    normalMask = createImage(physicalDevice, device, VK_FORMAT_R16G16B16A16_SFLOAT, width, height, target);
    depth = createImage(physicalDevice, device, depthFormat, width, height,
                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    output = createImage(physicalDevice, device, VK_FORMAT_R8G8B8A8_SRGB, width, height,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
}

HostTargets::~HostTargets() {
    for (HostImage* image : {&output, &depth, &normalMask, &specular, &color})
        destroyImage(device_, *image);
}

TargetFormats HostTargets::formats() const {
    return {{color.format, specular.format, normalMask.format}, depth.format, reversedZ};
}

VkImageLayout HostTargets::depthLayout() const {
    return hasStencil(depth.format) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                    : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
}

} // namespace glint::host
