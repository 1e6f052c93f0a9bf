#pragma once
// The one place synchronization2 barrier structs are filled in. The render graph records
// its plan's barriers through these; so do the few one-off uploads and readbacks outside
// any graph (scene upload, readImage), where there is no plan.
#include <span>
#include <vulkan/vulkan.h>

namespace glint::gpu {

struct ImageBarrierDesc {
    VkImage image = VK_NULL_HANDLE;
    VkImageSubresourceRange range{};
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

struct BufferBarrierDesc {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
};

// One queue family: no ownership transfer. Buffers: the whole buffer.
VkImageMemoryBarrier2 imageBarrier(const ImageBarrierDesc& desc);
VkBufferMemoryBarrier2 bufferBarrier(const BufferBarrierDesc& desc);

// One vkCmdPipelineBarrier2 for all of them; nothing is recorded when both are empty.
void cmdBarriers(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                 std::span<const VkBufferMemoryBarrier2> buffers = {});
inline void cmdBarrier(VkCommandBuffer cmd, const ImageBarrierDesc& image) {
    const VkImageMemoryBarrier2 b = imageBarrier(image);
    cmdBarriers(cmd, {&b, 1});
}
inline void cmdBarrier(VkCommandBuffer cmd, const BufferBarrierDesc& buffer) {
    const VkBufferMemoryBarrier2 b = bufferBarrier(buffer);
    cmdBarriers(cmd, {}, {&b, 1});
}

} // namespace glint::gpu
