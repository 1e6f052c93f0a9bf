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

AccessInfo accessInfo(Access access, PassKind pass, ResourceKind resource);

// Whether the access can be declared on this kind of resource at all.
bool validFor(Access access, ResourceKind resource);

} // namespace glint::graph
