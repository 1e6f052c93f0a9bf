// Phase 6: memory plan. Transient resources whose lifetimes do not overlap share memory:
// each is placed at the lowest aligned offset of a block (one block per memory-type set)
// that no lifetime-overlapping resident occupies. Larger resources are placed first.
// Resources that take over memory get their first barriers extended to wait for the
// previous residents' last accesses.
#include "graph/access_info.h"
#include "graph/compile_phases.h"

#include <algorithm>
#include <map>

namespace glint::graph::detail {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

bool lifetimesOverlap(const ResourcePlan& a, const ResourcePlan& b) {
    return a.firstUse <= b.lastUse && b.firstUse <= a.lastUse;
}

struct Placed {
    ResourceId id;
    VkDeviceSize offset;
    VkDeviceSize size;
};

// Lowest offset >= 0, aligned, where [offset, offset+size) misses every conflicting range.
VkDeviceSize findOffset(const std::vector<Placed>& conflicts, VkDeviceSize size, VkDeviceSize alignment) {
    std::vector<VkDeviceSize> candidates{0};
    for (const Placed& c : conflicts)
        candidates.push_back(alignUp(c.offset + c.size, alignment));
    std::sort(candidates.begin(), candidates.end());
    for (VkDeviceSize offset : candidates) {
        const bool clear = std::none_of(conflicts.begin(), conflicts.end(), [&](const Placed& c) {
            return offset < c.offset + c.size && c.offset < offset + size;
        });
        if (clear)
            return offset;
    }
    return candidates.back(); // unreachable: the last candidate is past every conflict
}

// Every stage and write access the resource sees in the graph: what a successor in the
// same memory must wait for.
std::pair<VkPipelineStageFlags2, VkAccessFlags2> allAccesses(const GraphDesc& desc,
                                                             const CompiledGraph& graph, ResourceId r) {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 writes = 0;
    for (const PassPlan& plan : graph.passes) {
        const PassDecl& pass = desc.passes[plan.pass];
        for (const AccessDecl& a : pass.accesses)
            if (a.resource == r) {
                const AccessInfo info = accessInfo(a.access, pass.kind, desc.resources[r].kind);
                stages |= info.stage;
                if (info.write)
                    writes |=
                        info.access &
                        (VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
            }
    }
    return {stages, writes};
}

void waitForPreviousResidents(const GraphDesc& desc, CompiledGraph& graph, ResourceId r) {
    ResourcePlan& plan = graph.resources[r];
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    for (ResourceId before : plan.aliasedAfter) {
        auto [s, a] = allAccesses(desc, graph, before);
        stages |= s;
        access |= a;
    }
    if (desc.resources[r].kind == ResourceKind::Texture) {
        // First touch of each mip (a transition from UNDEFINED) is where the memory changes hands.
        for (PassPlan& pass : graph.passes)
            for (ImageBarrier& b : pass.barriers.images)
                if (b.resource == r && b.oldLayout == VK_IMAGE_LAYOUT_UNDEFINED) {
                    b.srcStage |= stages;
                    b.srcAccess |= access;
                }
        return;
    }
    PassPlan& first = graph.passes[plan.firstUse];
    for (BufferBarrier& b : first.barriers.buffers)
        if (b.resource == r) {
            b.srcStage |= stages;
            b.srcAccess |= access;
            return;
        }
    const PassDecl& pass = desc.passes[first.pass];
    BufferBarrier b;
    b.resource = r;
    b.srcStage = stages;
    b.srcAccess = access;
    for (const AccessDecl& a : pass.accesses)
        if (a.resource == r) {
            const AccessInfo info = accessInfo(a.access, pass.kind, ResourceKind::Buffer);
            b.dstStage |= info.stage;
            b.dstAccess |= info.access;
        }
    first.barriers.buffers.push_back(b);
}

} // namespace

void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                CompiledGraph& graph) {
    MemoryPlan& memory = graph.memory;
    memory.aliasing = options.aliasing;
    std::vector<ResourceId> transient;
    std::vector<MemoryRequirements> reqs(desc.resources.size());
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        ResourcePlan& plan = graph.resources[r];
        if (!plan.used || !plan.aliasable)
            continue;
        reqs[r] = requirements(r, desc.resources[r], plan);
        plan.memorySize = reqs[r].size;
        memory.bytesWithoutAliasing += reqs[r].size;
        transient.push_back(r);
    }
    std::stable_sort(transient.begin(), transient.end(),
                     [&](ResourceId a, ResourceId b) { return reqs[a].size > reqs[b].size; });

    std::map<uint32_t, uint32_t> blockForTypeBits;
    std::vector<std::vector<Placed>> placed;
    for (ResourceId r : transient) {
        ResourcePlan& plan = graph.resources[r];
        uint32_t block = kInvalidId;
        if (options.aliasing) {
            auto it = blockForTypeBits.find(reqs[r].memoryTypeBits);
            if (it != blockForTypeBits.end())
                block = it->second;
        }
        if (block == kInvalidId) {
            block = static_cast<uint32_t>(memory.blocks.size());
            memory.blocks.push_back({0, reqs[r].memoryTypeBits, {}});
            placed.emplace_back();
            if (options.aliasing)
                blockForTypeBits[reqs[r].memoryTypeBits] = block;
        }
        std::vector<Placed> conflicts;
        for (const Placed& p : placed[block])
            if (lifetimesOverlap(graph.resources[p.id], plan))
                conflicts.push_back(p);
        const VkDeviceSize offset =
            findOffset(conflicts, reqs[r].size, std::max<VkDeviceSize>(1, reqs[r].alignment));
        plan.memoryBlock = block;
        plan.memoryOffset = offset;
        placed[block].push_back({r, offset, reqs[r].size});
        MemoryBlockPlan& b = memory.blocks[block];
        b.size = std::max(b.size, offset + reqs[r].size);
        b.residents.push_back(r);
    }
    for (const MemoryBlockPlan& b : memory.blocks)
        memory.bytesWithAliasing += b.size;
    // Residents sharing bytes never share time: the later one waits for the earlier one.
    for (const auto& residents : placed)
        for (const Placed& a : residents)
            for (const Placed& b : residents) {
                const bool sharesMemory =
                    a.id != b.id && a.offset < b.offset + b.size && b.offset < a.offset + a.size;
                if (sharesMemory && graph.resources[a.id].lastUse < graph.resources[b.id].firstUse)
                    graph.resources[b.id].aliasedAfter.push_back(a.id);
            }
    for (ResourceId r : transient)
        std::sort(graph.resources[r].aliasedAfter.begin(), graph.resources[r].aliasedAfter.end());
    for (ResourceId r : transient)
        if (!graph.resources[r].aliasedAfter.empty())
            waitForPreviousResidents(desc, graph, r);
}

} // namespace glint::graph::detail
