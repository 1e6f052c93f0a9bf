#include "gpu/barrier.h"

namespace glint::gpu {

VkImageMemoryBarrier2 imageBarrier(const ImageBarrierDesc& d) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = d.srcStage;
    b.srcAccessMask = d.srcAccess;
    b.dstStageMask = d.dstStage;
    b.dstAccessMask = d.dstAccess;
    b.oldLayout = d.oldLayout;
    b.newLayout = d.newLayout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = d.image;
    b.subresourceRange = d.range;
    return b;
}

VkBufferMemoryBarrier2 bufferBarrier(const BufferBarrierDesc& d) {
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = d.srcStage;
    b.srcAccessMask = d.srcAccess;
    b.dstStageMask = d.dstStage;
    b.dstAccessMask = d.dstAccess;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = d.buffer;
    b.size = VK_WHOLE_SIZE;
    return b;
}

void cmdBarriers(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                 std::span<const VkBufferMemoryBarrier2> buffers) {
    if (images.empty() && buffers.empty())
        return;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
    dep.pImageMemoryBarriers = images.data();
    dep.bufferMemoryBarrierCount = static_cast<uint32_t>(buffers.size());
    dep.pBufferMemoryBarriers = buffers.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace glint::gpu
