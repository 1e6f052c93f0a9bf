#pragma once
// The one table that turns a declared Access into Vulkan synchronization terms.
#include "graph/graph_types.h"

namespace glint::graph {

struct AccessInfo {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED; // textures only
    VkImageUsageFlags imageUsage = 0;
    VkBufferUsageFlags bufferUsage = 0;
    bool write = false;
};

// Every access bit that writes memory: only writes need to be made available, so barriers
// carry these in their source access masks. The one definition the barrier and memory
// plans share (a second, narrower copy once disagreed with this one).
constexpr VkAccessFlags2 kWriteAccessBits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

AccessInfo accessInfo(Access access, PassKind pass, ResourceKind resource);

// Whether the access can be declared on this kind of resource at all.
bool validFor(Access access, ResourceKind resource);

} // namespace glint::graph
