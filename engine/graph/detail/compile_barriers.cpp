// Phase 5: barrier plan. Tracks every subresource (per mip) through the ordered passes
// and emits, per pass, one batch of synchronization2 barriers: layout transitions, RAW,
// WAR and WAW hazards; then restores imported resources to their declared final state.
// Also derives attachment load/store ops from first and last use.
//
// One walk over the kept passes' accesses does everything (issue 13): the per-pass merge
// keeps its uses sorted as it inserts (a pass's accesses mostly arrive in order, each
// resource once), the content each access reads is marked on its subresource's state,
// and the store ops that depend on those marks are settled after the walk. Resources
// whose state comes from outside the frame (imports, history) are listed once, so the
// set-up and the final barriers never visit the rest.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {
namespace {

using Use = MergedUse;

// readProducer value of a mip whose content from more than one pass is read.
constexpr PassId kSeveralProducers = kInvalidId - 1;

// Whether `use` needs a barrier; if so, its masks and layouts go into `b`. Updates the
// state as if the use happened.
inline bool transition(SyncState& s, const Use& use, ImageBarrier& b) {
    const bool layoutChange = s.layout != use.layout;
    b.oldLayout = s.layout;
    b.newLayout = use.layout;
    b.dstStage = use.stage;
    b.dstAccess = use.access;
    // Chain through earlier barriers (a layout transition may have been the last write).
    b.srcStage = s.writeStage | s.readStages;
    b.srcAccess = s.writeAccess;
    if (!use.write && !layoutChange) {
        const bool covered =
            (s.readStages & use.stage) == use.stage && (s.readAccess & use.access) == use.access;
        const bool pending = s.writeStage != VK_PIPELINE_STAGE_2_NONE || s.writeAccess != VK_ACCESS_2_NONE;
        s.readStages |= use.stage;
        s.readAccess |= use.access;
        return !covered && pending;
    }
    s.layout = use.layout;
    if (use.write) {
        s.writeStage = use.stage;
        s.writeAccess = use.access & kWriteAccessBits;
        s.readStages = VK_PIPELINE_STAGE_2_NONE;
        s.readAccess = VK_ACCESS_2_NONE;
    } else {
        // A layout transition is a write, ordered before this barrier's destination stages
        // only: a later read in the same layout at another stage must wait for it, so
        // those stages join the pending write (which chains to the transition).
        s.writeStage |= use.stage;
        s.readStages = use.stage;
        s.readAccess = use.access;
    }
    return true;
}

inline bool sameBarrier(const ImageBarrier& a, const ImageBarrier& b) {
    return a.resource == b.resource && a.srcStage == b.srcStage && a.srcAccess == b.srcAccess &&
           a.dstStage == b.dstStage && a.dstAccess == b.dstAccess && a.oldLayout == b.oldLayout &&
           a.newLayout == b.newLayout;
}

// Adjacent mips with identical transitions become one barrier.
inline void appendMerged(std::vector<ImageBarrier>& out, const ImageBarrier& b) {
    if (!out.empty() && out.back().baseMip + out.back().mipCount == b.baseMip && sameBarrier(out.back(), b)) {
        ++out.back().mipCount;
        return;
    }
    out.push_back(b);
}

inline bool bufferTransition(SyncState& s, const Use& use, BufferBarrier& b) {
    b.dstStage = use.stage;
    b.dstAccess = use.access;
    b.srcStage = s.writeStage | s.readStages;
    b.srcAccess = s.writeAccess;
    if (!use.write) {
        const bool covered =
            (s.readStages & use.stage) == use.stage && (s.readAccess & use.access) == use.access;
        const bool pending = s.writeStage != VK_PIPELINE_STAGE_2_NONE;
        s.readStages |= use.stage;
        s.readAccess |= use.access;
        return !covered && pending;
    }
    const bool hazard = s.writeStage != VK_PIPELINE_STAGE_2_NONE || s.readStages != VK_PIPELINE_STAGE_2_NONE;
    s.writeStage = use.stage;
    s.writeAccess = use.access & kWriteAccessBits;
    s.readStages = VK_PIPELINE_STAGE_2_NONE;
    s.readAccess = VK_ACCESS_2_NONE;
    return hazard;
}

// Merges one access of one mip into the pass's uses, kept sorted by state (= by resource,
// then mip) and unique: scanning from the back, an access in order costs one compare.
// Merges happen in access order, so the last access's layout wins, as it always did.
inline void addImageUse(std::vector<SubresourceUse>& uses, uint32_t state, ResourceId resource, uint32_t mip,
                        const AccessInfo& info) {
    std::size_t i = uses.size();
    while (i > 0 && uses[i - 1].state > state)
        --i;
    if (i > 0 && uses[i - 1].state == state) {
        Use& u = uses[i - 1].use;
        u.stage |= info.stage;
        u.access |= info.access;
        u.layout = info.layout;
        u.write |= info.write;
        return;
    }
    const SubresourceUse added{state, resource, mip, {info.stage, info.access, info.layout, info.write}};
    if (i == uses.size())
        uses.push_back(added);
    else
        uses.insert(uses.begin() + static_cast<std::ptrdiff_t>(i), added);
}

Use& findOrAddBuffer(std::vector<std::pair<ResourceId, Use>>& uses, ResourceId resource) {
    for (auto& [r, u] : uses)
        if (r == resource)
            return u;
    uses.push_back({resource, Use{}});
    return uses.back().second;
}

// A kept pass reads `producer`'s content of the mip behind `state`.
inline void markRead(Workspace& ws, uint32_t state, PassId producer) {
    PassId& seen = ws.readProducer[state];
    if (seen == producer)
        return;
    if (seen == kInvalidId) {
        seen = producer;
        return;
    }
    if (seen != kSeveralProducers) {
        ws.readOverflow.push_back({state, seen});
        seen = kSeveralProducers;
    }
    ws.readOverflow.push_back({state, producer});
}

// Offsets and initial states: every resource starts unknown (UNDEFINED, nothing pending)
// except the boundary ones, whose declarations say what the frame finds.
void initialStates(const GraphDesc& desc, Workspace& ws) {
    const std::size_t resourceCount = desc.resources.size();
    ws.stateOffset.resize(resourceCount + 1);
    ws.boundary.clear();
    uint32_t stateCount = 0;
    for (ResourceId r = 0; r < resourceCount; ++r) {
        const ResourceFacts& f = ws.facts[r];
        ws.stateOffset[r] = stateCount;
        stateCount += f.kind == ResourceKind::Texture ? ws.index.mips[r] : 1;
        if (f.imported || f.hasHistory || f.isHistory)
            ws.boundary.push_back(r);
    }
    ws.stateOffset[resourceCount] = stateCount;
    ws.states.assign(stateCount, SyncState{});
    ws.readProducer.assign(stateCount, kInvalidId);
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

// Load op, layout and extent of an attachment; its store op unless it waits for the
// content marks (then a PendingStore).
void addAttachment(const AccessDecl& a, const AccessInfo& info, uint32_t passIndex, Workspace& ws,
                   CompiledGraph& graph) {
    PassPlan& passPlan = graph.passes[passIndex];
    const ResourceFacts& res = ws.facts[a.resource];
    AttachmentPlan att;
    att.resource = a.resource;
    att.mip = a.range.baseMip;
    att.depth = a.access != Access::ColorAttachment;
    att.layout = info.layout;
    // Per mip: at version > 0 the mip may still hold nothing (only other mips written).
    const bool hasContent =
        versionContent(ws.index, a.resource, a.version)[att.mip] != kInvalidId || res.initialContent;
    if (a.clear) {
        att.load = VK_ATTACHMENT_LOAD_OP_CLEAR;
        att.clear = *a.clear;
    } else {
        att.load = hasContent ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    // Store what someone reads later or what leaves the graph; "read later" is known
    // once every kept pass has marked what it reads.
    if (a.access == Access::DepthRead) {
        att.store = VK_ATTACHMENT_STORE_OP_NONE;
    } else if (res.imported || res.hasHistory || res.output) {
        att.store = VK_ATTACHMENT_STORE_OP_STORE;
    } else {
        att.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        ws.pendingStores.push_back({passIndex, static_cast<uint32_t>(passPlan.attachments.size()),
                                    ws.stateOffset[a.resource] + att.mip, passPlan.pass});
    }
    const Extent& e = graph.resources[a.resource].extent;
    passPlan.renderExtent = {std::max(1u, e.width >> att.mip), std::max(1u, e.height >> att.mip)};
    passPlan.attachments.push_back(att);
}

// One pass: merge its accesses per subresource (one pass, one state change), mark the
// content it reads, plan its attachments, then emit its barriers.
void planPass(const GraphDesc& desc, uint32_t passIndex, Workspace& ws, CompiledGraph& graph) {
    const PassId p = graph.passes[passIndex].pass;
    const PassDecl& pass = desc.passes[p];
    auto& imageUses = ws.imageUses;
    auto& bufferUses = ws.bufferUses;
    imageUses.clear();
    bufferUses.clear();
    for (const AccessDecl& a : pass.accesses) {
        const ResourceId r = a.resource;
        const ResourceKind kind = ws.facts[r].kind;
        const AccessInfo& info = accessInfo(a.access, pass.kind, kind);
        if (kind == ResourceKind::Buffer) {
            Use& u = findOrAddBuffer(bufferUses, r);
            u.stage |= info.stage;
            u.access |= info.access;
            u.write |= info.write;
            continue;
        }
        const uint32_t first = ws.stateOffset[r];
        const uint32_t end = mipEnd(a, ws.stateOffset[r + 1] - first);
        for (uint32_t m = a.range.baseMip; m < end; ++m)
            addImageUse(imageUses, first + m, r, m, info);
        // A write is stored only if some reader, of any version, sees it (not only the
        // next version): mark every mip content this pass reads, by its producer.
        if (needsContent(a)) {
            const PassId* content = versionContent(ws.index, r, a.version);
            for (uint32_t m = a.range.baseMip; m < end; ++m)
                if (content[m] != kInvalidId && content[m] != p)
                    markRead(ws, first + m, content[m]);
        }
        if (isAttachment(a.access))
            addAttachment(a, info, passIndex, ws, graph);
    }
    BarrierBatch& barriers = graph.passes[passIndex].barriers;
    for (const SubresourceUse& u : imageUses) {
        ImageBarrier b;
        if (transition(ws.states[u.state], u.use, b)) {
            b.resource = u.resource;
            b.baseMip = u.mip;
            appendMerged(barriers.images, b);
        }
    }
    for (const auto& [r, use] : bufferUses) {
        BufferBarrier b;
        if (bufferTransition(ws.states[ws.stateOffset[r]], use, b)) {
            b.resource = r;
            barriers.buffers.push_back(b);
        }
    }
}

void settleStores(Workspace& ws, CompiledGraph& graph) {
    if (!ws.readOverflow.empty())
        std::sort(ws.readOverflow.begin(), ws.readOverflow.end());
    for (const PendingStore& s : ws.pendingStores) {
        const PassId seen = ws.readProducer[s.state];
        const bool read =
            seen == s.producer ||
            (seen == kSeveralProducers && std::binary_search(ws.readOverflow.begin(), ws.readOverflow.end(),
                                                             std::pair{s.state, s.producer}));
        if (read)
            graph.passes[s.passIndex].attachments[s.attachment].store = VK_ATTACHMENT_STORE_OP_STORE;
    }
}

// Leave imported resources as declared, and history for the next frame to read.
void finalBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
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

} // namespace

void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    initialStates(desc, ws);
    ws.readOverflow.clear();
    ws.pendingStores.clear();
    for (uint32_t i = 0; i < graph.passes.size(); ++i)
        planPass(desc, i, ws, graph);
    settleStores(ws, graph);
    finalBarriers(desc, ws, graph);
}

} // namespace glint::graph::detail
