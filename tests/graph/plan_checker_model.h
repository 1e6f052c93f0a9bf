#pragma once
// The checker's own model of accesses (what a pass does to a subresource, at which
// stages, with which access bits, in which layout) and of stage/access mask inclusion.
// Written from the Vulkan spec, independently of engine/graph/detail/access_info.cpp.
#include "graph/graph_desc.h"

namespace glint::testing::model {

struct Op {
    VkPipelineStageFlags2 stages = 0; // every stage the operation runs in (expanded)
    VkAccessFlags2 access = 0;
    bool write = false;
};

struct AccessModel {
    Op op;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED; // textures
    bool write = false;                               // makes a new version
    bool attachment = false;
};

AccessModel describe(graph::Access access, graph::PassKind pass, graph::ResourceKind resource);

// Whether the access needs what earlier writes left in the mips it names: true reads,
// read-write, attachment loads, and writes of a later version (which keep what they do
// not overwrite, as the graph documents).
bool needsEarlierContent(const graph::AccessDecl& access, bool initialContent);

VkPipelineStageFlags2 expandStages(VkPipelineStageFlags2 stages);
// The write bits of an access mask (only writes need to be made available).
VkAccessFlags2 writeBits(VkAccessFlags2 access);
// Whether `mask` (as written in a barrier) includes every bit of `access`.
bool accessCovered(VkAccessFlags2 mask, VkAccessFlags2 access);

} // namespace glint::testing::model
