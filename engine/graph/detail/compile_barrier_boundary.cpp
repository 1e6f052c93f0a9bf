// Phase 5, the frame's boundary: the states resources enter the frame in (unknown, or as
// an import or the last frame's history left them) and the final barriers that leave
// imports as declared and history for the next frame. Only the boundary resources, listed
// once per compile, are visited for either.
#include "graph/detail/access_info.h"
#include "graph/detail/barrier_state.h"

#include <algorithm>

namespace glint::graph::detail {

// Initial states: every resource starts unknown (UNDEFINED, nothing pending) except the
// boundary ones, whose declarations say what the frame finds. planLifetimes laid out the
// states (ws.stateOffset, ws.maxMips) and listed the boundary resources (ws.boundary).
void initialBarrierStates(const GraphDesc& desc, Workspace& ws) {
    const uint32_t stateCount = ws.stateOffset[desc.resources.size()];
    ws.states.assign(stateCount, SyncState{});
    ws.readProducer.assign(stateCount, kUnwatched);
    for (const ResourceId r : ws.boundary) {
        const ResourceDecl& res = desc.resources[r];
        SyncState initial;
        if (res.imported) {
            initial.layout = res.importedState.initialLayout;
            initial.writeStage = res.importedState.initialStage;
            initial.writeAccess = res.importedState.initialAccess & kWriteAccessBits;
        } else if (res.historyOf != kInvalidId) {
            initial.layout = desc.resources[res.historyOf].historyLayout; // left so by the last frame
        } else if (res.hasHistory) {
            // Last frame this image was the history and was read; wait for that before reuse.
            initial.readStages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        }
        if (res.kind == ResourceKind::Buffer) {
            // A buffer starts with the import's pending write only (no layout, no history).
            SyncState buffer;
            if (res.imported) {
                buffer.writeStage = initial.writeStage;
                buffer.writeAccess = initial.writeAccess;
            }
            initial = buffer;
        }
        std::fill(ws.states.begin() + ws.stateOffset[r], ws.states.begin() + ws.stateOffset[r + 1], initial);
    }
}

// Leave imported resources as declared, and history for the next frame to read.
void planFinalBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    graph.finalBarriers.images.clear();
    graph.finalBarriers.buffers.clear();
    for (const ResourceId r : ws.boundary) {
        const ResourceDecl& res = desc.resources[r];
        Use final;
        if (res.imported && res.importedState.finalLayout != VK_IMAGE_LAYOUT_UNDEFINED) {
            final.layout = res.importedState.finalLayout;
            final.stage = res.importedState.finalStage;
            final.access = res.importedState.finalAccess;
        } else if (res.imported) {
            // Left in its last layout, but the declared next user still waits for the
            // graph's writes (final.layout UNDEFINED: per mip, keep the layout it has).
            final.stage = res.importedState.finalStage;
            final.access = res.importedState.finalAccess;
        } else if ((res.hasHistory || res.historyOf != kInvalidId) && graph.resources[r].used) {
            // Both images of a pair end in the history layout: either may be next frame's
            // `previous` (the executor swaps them only after a frame that wrote `current`).
            final.layout = (res.hasHistory ? res : desc.resources[res.historyOf]).historyLayout;
            final.stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
            final.access = VK_ACCESS_2_MEMORY_READ_BIT;
        } else {
            continue;
        }
        if (res.kind == ResourceKind::Buffer) {
            const SyncState& s = ws.states[ws.stateOffset[r]];
            if (s.writeStage != VK_PIPELINE_STAGE_2_NONE && graph.resources[r].used)
                graph.finalBarriers.buffers.push_back(
                    {r, s.writeStage | s.readStages, s.writeAccess, final.stage, final.access});
            continue;
        }
        for (uint32_t m = 0; m < ws.stateOffset[r + 1] - ws.stateOffset[r]; ++m) {
            const SyncState& s = ws.states[ws.stateOffset[r] + m];
            const bool pendingWrite = s.writeStage != VK_PIPELINE_STAGE_2_NONE;
            const VkImageLayout target = final.layout == VK_IMAGE_LAYOUT_UNDEFINED ? s.layout : final.layout;
            if (s.layout == target && (!pendingWrite || !graph.resources[r].used))
                continue;
            ImageBarrier b;
            b.resource = r;
            b.baseMip = m;
            b.srcStage = s.writeStage | s.readStages;
            b.srcAccess = s.writeAccess;
            b.dstStage = final.stage;
            b.dstAccess = final.access;
            b.oldLayout = s.layout;
            b.newLayout = target;
            appendMerged(graph.finalBarriers.images, b);
        }
    }
}

} // namespace glint::graph::detail
