#include "gpu/readback.h"

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/format.h"
#include "gpu/image.h"

#include <cstring>

namespace glint::gpu {

HostImage readImage(Context& context, const Image& image, VkImageLayout layout, VkPipelineStageFlags2 stage,
                    VkAccessFlags2 access, uint32_t mip) {
    HostImage out;
    const VkExtent2D extent = image.mipExtent(mip);
    out.width = extent.width;
    out.height = extent.height;
    out.format = image.desc().format;
    out.bytesPerTexel = formatInfo(out.format).bytesPerTexel;
    const VkDeviceSize bytes = VkDeviceSize(out.width) * out.height * out.bytesPerTexel;
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);

    const VkImageAspectFlags aspect = aspectFlags(out.format) & ~VK_IMAGE_ASPECT_STENCIL_BIT;
    const VkImageSubresourceRange range{aspectFlags(out.format), mip, 1, 0, 1};
    context.submitAndWait([&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toCopy{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        toCopy.srcStageMask = stage;
        toCopy.srcAccessMask = access;
        toCopy.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        toCopy.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
        toCopy.oldLayout = layout;
        toCopy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        toCopy.image = image.handle();
        toCopy.subresourceRange = range;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.imageMemoryBarrierCount = 1;
        dep.pImageMemoryBarriers = &toCopy;
        vkCmdPipelineBarrier2(cmd, &dep);

        VkBufferImageCopy region{};
        region.imageSubresource = {aspect, mip, 0, 1};
        region.imageExtent = {out.width, out.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1,
                               &region);

        VkImageMemoryBarrier2 back = toCopy;
        back.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        back.srcAccessMask = 0;
        back.dstStageMask = stage;
        back.dstAccessMask = access;
        back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        back.newLayout = layout;
        VkBufferMemoryBarrier2 host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        host.buffer = staging.handle();
        host.size = VK_WHOLE_SIZE;
        dep.pImageMemoryBarriers = &back;
        dep.bufferMemoryBarrierCount = 1;
        dep.pBufferMemoryBarriers = &host;
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    out.bytes.resize(bytes);
    std::memcpy(out.bytes.data(), staging.mapped(), bytes);
    return out;
}

} // namespace glint::gpu
