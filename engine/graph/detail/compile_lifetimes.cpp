// Phase 4: lifetimes. For every resource that a kept pass touches: extent, mips, usage
// flags derived from its accesses, and the first and last pass (in execution order).
// The same walk over the accesses also collects, per resource, the stages and writes of
// all its uses (ws.uses), which the memory plan's alias waits need: one walk instead of two.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

namespace glint::graph::detail {

void planLifetimes(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    const GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    graph.resources.resize(resourceCount);
    ResourcePlan* plans = graph.resources.data();
    const ResourceFacts* facts = ws.facts.data();
    for (ResourceId r = 0; r < resourceCount; ++r) {
        // Field by field rather than `plan = ResourcePlan{}`: aliasedAfter keeps its storage,
        // and the memory plan's fields are written here once instead of twice.
        ResourcePlan& plan = plans[r];
        const ResourceFacts& f = facts[r];
        plan.used = false;
        plan.imageUsage = 0;
        plan.bufferUsage = 0;
        plan.firstUse = kInvalidId;
        plan.lastUse = kInvalidId;
        plan.aliasable = !f.imported && !f.hasHistory && !f.isHistory;
        plan.memoryBlock = kInvalidId;
        plan.memoryOffset = 0;
        plan.memorySize = 0;
        plan.aliasedAfter.clear();
        if (f.kind == ResourceKind::Texture) {
            const ResourceDecl& res = desc.resources[r];
            const ResourceDecl& shape = res.historyOf != kInvalidId ? desc.resources[res.historyOf] : res;
            plan.extent = index.extents[r];
            plan.mipLevels = index.mips[r];
            plan.layers = shape.texture.layers;
        } else {
            plan.extent = Extent{};
            plan.mipLevels = 1;
            plan.layers = 1;
        }
    }
    ws.uses.assign(resourceCount, StageAccess{});
    StageAccess* uses = ws.uses.data();
    const auto passCount = static_cast<uint32_t>(graph.passes.size());
    for (uint32_t i = 0; i < passCount; ++i) {
        const PassDecl& pass = desc.passes[graph.passes[i].pass];
        const PassKind kind = pass.kind;
        for (const AccessDecl& a : pass.accesses) {
            const ResourceId r = a.resource;
            ResourcePlan& plan = plans[r];
            const AccessInfo& info = accessInfo(a.access, kind, facts[r].kind);
            // Passes come in execution order: the first access sets firstUse, each one lastUse.
            if (!plan.used) {
                plan.used = true;
                plan.firstUse = i;
            }
            plan.lastUse = i;
            plan.imageUsage |= info.imageUsage;
            plan.bufferUsage |= info.bufferUsage;
            uses[r].stages |= info.stage;
            uses[r].writes |= info.access & kWriteAccessBits;
        }
    }
    // The two images of a history pair trade roles, so each needs the other's usage too,
    // plus transfer-dst for the clear that gives the first frame a defined history.
    for (ResourceId r = 0; r < resourceCount; ++r) {
        if (!facts[r].isHistory)
            continue;
        const ResourceId current = desc.resources[r].historyOf;
        const VkImageUsageFlags both =
            plans[r].imageUsage | plans[current].imageUsage | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        plans[r].imageUsage = plans[current].imageUsage = both;
    }
}

} // namespace glint::graph::detail
