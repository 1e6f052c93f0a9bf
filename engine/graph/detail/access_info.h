#pragma once
// The one table that turns a declared Access into Vulkan synchronization terms.
#include "graph/graph_types.h"

#include <cstddef>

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

constexpr std::size_t kAccessCount = static_cast<std::size_t>(Access::IndirectRead) + 1;
constexpr std::size_t kPassKindCount = static_cast<std::size_t>(PassKind::Transfer) + 1;
constexpr std::size_t kResourceKindCount = static_cast<std::size_t>(ResourceKind::Buffer) + 1;

// Every (access, pass kind, resource kind) answer, computed once (access_info.cpp): the
// compiler asks for each access of each frame, so the lookup is an inlined index.
struct AccessInfoTable {
    AccessInfo entries[kAccessCount][kPassKindCount][kResourceKindCount];
};
extern const AccessInfoTable kAccessInfoTable;

inline const AccessInfo& accessInfo(Access access, PassKind pass, ResourceKind resource) {
    static constexpr AccessInfo kNone{};
    const auto a = static_cast<std::size_t>(access);
    const auto p = static_cast<std::size_t>(pass);
    const auto r = static_cast<std::size_t>(resource);
    // A hand-built GraphDesc may hold any enum value: out of range gets the empty answer.
    if (a >= kAccessCount || p >= kPassKindCount || r >= kResourceKindCount)
        return kNone;
    return kAccessInfoTable.entries[a][p][r];
}

// Whether the access can be declared on this kind of resource at all.
bool validFor(Access access, ResourceKind resource);

} // namespace glint::graph
