// Phase 5, the memory plan's alias waits on buffers. The memory plan runs first and says,
// per alias successor, what the earlier residents of its memory did (Workspace::waits). An
// image takes that wait in the barrier that moves it out of UNDEFINED, as the barrier is
// made (addAliasWait, barrier_state.h). A buffer has no layout: its wait goes into the
// barrier of its first use, or into one of its own where that use needs none.
#include "graph/detail/barrier_state.h"

namespace glint::graph::detail {

void addBufferAliasWaits(const GraphDesc& desc, uint32_t passIndex, Workspace& ws, CompiledGraph& graph,
                         std::size_t& next) {
    PassPlan& plan = graph.passes[passIndex];
    uint8_t* const aliasState = ws.aliasState.data();
    const StageAccess* const waits = ws.waits.data();
    for (BufferBarrier& b : plan.barriers.buffers)
        if (aliasState[b.resource] != 0 && graph.resources[b.resource].firstUse == passIndex) {
            b.srcStage |= waits[b.resource].stages;
            b.srcAccess |= waits[b.resource].writes;
            aliasState[b.resource] = 2;
        }
    // In first-use order: those first used here are next, and every later pass's come after.
    const std::vector<ResourceId>& pending = ws.aliasedBuffers;
    for (; next < pending.size() && graph.resources[pending[next]].firstUse == passIndex; ++next) {
        const ResourceId r = pending[next];
        if (aliasState[r] != 1) // a barrier of this pass carries the wait already
            continue;
        const PassDecl& pass = desc.passes[plan.pass];
        BufferBarrier b;
        b.resource = r;
        b.srcStage = waits[r].stages;
        b.srcAccess = waits[r].writes;
        for (const AccessDecl& a : pass.accesses)
            if (a.resource == r) {
                const AccessInfo& info = accessInfo(a.access, pass.kind, ResourceKind::Buffer);
                b.dstStage |= info.stage;
                b.dstAccess |= info.access;
            }
        plan.barriers.buffers.push_back(b);
    }
}

} // namespace glint::graph::detail
