// Phase 4: lifetimes. For every resource that a kept pass touches: extent, mips, usage
// flags derived from its accesses, and the first and last pass (in execution order).
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {

void planLifetimes(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    const GraphIndex& index = ws.index;
    graph.resources.resize(desc.resources.size());
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        ResourcePlan& plan = graph.resources[r];
        std::vector<ResourceId> aliasedAfter = std::move(plan.aliasedAfter); // keeps its storage
        aliasedAfter.clear();
        plan = ResourcePlan{};
        plan.aliasedAfter = std::move(aliasedAfter);
        if (res.kind == ResourceKind::Texture) {
            const ResourceDecl& shape = res.historyOf != kInvalidId ? desc.resources[res.historyOf] : res;
            plan.extent = index.extents[r];
            plan.mipLevels = index.mips[r];
            plan.layers = shape.texture.layers;
        }
        plan.aliasable = !res.imported && !res.hasHistory && res.historyOf == kInvalidId;
    }
    for (uint32_t i = 0; i < graph.passes.size(); ++i) {
        const PassDecl& pass = desc.passes[graph.passes[i].pass];
        for (const AccessDecl& a : pass.accesses) {
            ResourcePlan& plan = graph.resources[a.resource];
            const AccessInfo& info = accessInfo(a.access, pass.kind, ws.facts[a.resource].kind);
            plan.used = true;
            plan.imageUsage |= info.imageUsage;
            plan.bufferUsage |= info.bufferUsage;
            plan.firstUse = std::min(plan.firstUse, i);
            plan.lastUse = plan.lastUse == kInvalidId ? i : std::max(plan.lastUse, i);
        }
    }
    // The two images of a history pair trade roles, so each needs the other's usage too,
    // plus transfer-dst for the clear that gives the first frame a defined history.
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceId current = desc.resources[r].historyOf;
        if (current == kInvalidId)
            continue;
        const VkImageUsageFlags both = graph.resources[r].imageUsage | graph.resources[current].imageUsage |
                                       VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        graph.resources[r].imageUsage = graph.resources[current].imageUsage = both;
    }
}

} // namespace glint::graph::detail
