#pragma once
// The compiler's output: everything the executor needs to allocate and record a frame,
// and everything the exporters and tests inspect. Plain data.
#include "graph/graph_types.h"

#include <string>
#include <vector>

namespace glint::graph {

struct ImageBarrier {
    ResourceId resource = kInvalidId;
    uint32_t baseMip = 0;
    uint32_t mipCount = 1;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool operator==(const ImageBarrier&) const = default;
};

struct BufferBarrier {
    ResourceId resource = kInvalidId;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    bool operator==(const BufferBarrier&) const = default;
};

struct BarrierBatch {
    std::vector<ImageBarrier> images;
    std::vector<BufferBarrier> buffers;
    bool empty() const { return images.empty() && buffers.empty(); }
    bool operator==(const BarrierBatch&) const = default;
};

struct AttachmentPlan {
    ResourceId resource = kInvalidId;
    uint32_t mip = 0;
    bool depth = false;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
    ClearValue clear;
    bool operator==(const AttachmentPlan&) const = default;
};

struct PassPlan {
    PassId pass = kInvalidId;
    BarrierBatch barriers; // recorded as one vkCmdPipelineBarrier2 before the pass
    std::vector<AttachmentPlan> attachments;
    Extent renderExtent; // for graphics passes with attachments
    bool operator==(const PassPlan&) const = default;
};

struct ResourcePlan {
    bool used = false; // accessed by a pass that survived culling
    Extent extent;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    VkImageUsageFlags imageUsage = 0;
    VkBufferUsageFlags bufferUsage = 0;
    uint32_t firstUse = kInvalidId; // index into CompiledGraph::passes
    uint32_t lastUse = kInvalidId;
    bool aliasable = false; // transient: the memory plan may share its memory
    // Memory plan (aliasable resources only).
    uint32_t memoryBlock = kInvalidId;
    VkDeviceSize memoryOffset = 0;
    VkDeviceSize memorySize = 0;
    std::vector<ResourceId> aliasedAfter; // earlier residents of overlapping memory
    bool operator==(const ResourcePlan&) const = default;
};

// What the memory plan needs to know about one resource; supplied by the caller (the
// executor asks Vulkan; tests make it up).
struct MemoryRequirements {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    uint32_t memoryTypeBits = ~0u;
    bool operator==(const MemoryRequirements&) const = default;
};

struct MemoryBlockPlan {
    VkDeviceSize size = 0;
    uint32_t memoryTypeBits = ~0u;
    std::vector<ResourceId> residents;
    bool operator==(const MemoryBlockPlan&) const = default;
};

struct MemoryPlan {
    bool aliasing = true;
    std::vector<MemoryBlockPlan> blocks;
    VkDeviceSize bytesWithAliasing = 0;    // sum of block sizes
    VkDeviceSize bytesWithoutAliasing = 0; // sum of every transient resource's size
    bool operator==(const MemoryPlan&) const = default;
};

struct CompiledGraph {
    std::vector<PassPlan> passes;        // execution order, culled passes left out
    std::vector<bool> culled;            // by PassId
    std::vector<ResourcePlan> resources; // by ResourceId
    BarrierBatch finalBarriers;          // imported resources back to their final state
    MemoryPlan memory;

    // Index into `passes` of a pass, or kInvalidId if it was culled.
    uint32_t orderOf(PassId pass) const;
    bool operator==(const CompiledGraph&) const = default;
};

} // namespace glint::graph
