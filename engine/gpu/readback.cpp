#include "gpu/readback.h"

#include "gpu/barrier.h"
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
        cmdBarrier(cmd, ImageBarrierDesc{.image = image.handle(),
                                         .range = range,
                                         .srcStage = stage,
                                         .srcAccess = access,
                                         .dstStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                         .dstAccess = VK_ACCESS_2_TRANSFER_READ_BIT,
                                         .oldLayout = layout,
                                         .newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});

        VkBufferImageCopy region{};
        region.imageSubresource = {aspect, mip, 0, 1};
        region.imageExtent = {out.width, out.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1,
                               &region);

        const VkImageMemoryBarrier2 back = imageBarrier({.image = image.handle(),
                                                         .range = range,
                                                         .srcStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                                         .dstStage = stage,
                                                         .dstAccess = access,
                                                         .oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                                         .newLayout = layout});
        const VkBufferMemoryBarrier2 host = bufferBarrier({.buffer = staging.handle(),
                                                           .srcStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                                           .srcAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                           .dstStage = VK_PIPELINE_STAGE_2_HOST_BIT,
                                                           .dstAccess = VK_ACCESS_2_HOST_READ_BIT});
        cmdBarriers(cmd, {&back, 1}, {&host, 1});
    });
    out.bytes.resize(bytes);
    std::memcpy(out.bytes.data(), staging.mapped(), bytes);
    return out;
}

} // namespace glint::gpu
