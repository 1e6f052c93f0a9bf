// Phase 5: barrier plan. Tracks every subresource (per mip) through the ordered passes
// and emits, per pass, one batch of synchronization2 barriers: layout transitions, RAW,
// WAR and WAW hazards; then restores imported resources to their declared final state.
// Also derives attachment load/store ops from first and last use.
//
// One walk over the kept passes' accesses does everything (issue 13): a pass's uses are
// collected as (state, resource) keys and insertion-sorted (a few, mostly in order), so
// equal subresources merge as neighbours; reads of a mip that an undecided attachment
// store waits on mark whose content they see, and those store ops are settled after the
// walk. Resources whose state comes from outside the frame (imports, history) are listed
// once, so the set-up and the final barriers (compile_barrier_boundary.cpp) never visit
// the rest. A pass that names each resource once needs no merging and takes a shorter
// path (compile_barrier_single_use.cpp).
#include "graph/detail/access_info.h"
#include "graph/detail/barrier_state.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {

const InfoPointers kInfoPointers;

namespace {

// One pass's texture uses, in access order until sorted, in storage sized for the pass
// up front, so appending is a plain store.
struct PassUses {
    SubresourceUse* uses;
    uint32_t count = 0;

    // Room for `most` uses and the sentinel; the vector only grows.
    PassUses(Workspace& ws, std::size_t most) {
        if (ws.imageUses.size() < most + 1)
            ws.imageUses.resize(most + 1);
        uses = ws.imageUses.data();
    }

    void add(uint32_t state, ResourceId resource, const AccessInfo& info) {
        uses[count++] = {uint64_t{state} << 32 | resource, &info};
    }

    // Insertion sort, stable (a pass has few uses, mostly in order already), then a
    // sentinel that no state matches, so the merge loop needs no bounds check.
    void sort() {
        for (uint32_t i = 1; i < count; ++i) {
            const SubresourceUse u = uses[i];
            uint32_t j = i;
            for (; j > 0 && uses[j - 1].key > u.key; --j)
                uses[j] = uses[j - 1];
            uses[j] = u;
        }
        uses[count].key = ~uint64_t{0};
    }
};

Use& findOrAddBuffer(std::vector<std::pair<ResourceId, Use>>& uses, ResourceId resource) {
    for (auto& [r, u] : uses)
        if (r == resource)
            return u;
    uses.push_back({resource, Use{}});
    return uses.back().second;
}

// Load op, layout and extent of an attachment (a texture: validation allows no other); its
// store op unless it waits for the content marks (then a PendingStore). `decl` is read
// only for a clear value.
void addAttachment(const AccessRecord& a, const AccessDecl& decl, const AccessInfo& info, uint32_t passIndex,
                   const Flat& flat, Workspace& ws, CompiledGraph& graph) {
    PassPlan& passPlan = graph.passes[passIndex];
    const ResourceFacts& res = flat.facts[a.resource];
    AttachmentPlan att;
    att.resource = a.resource;
    att.mip = a.mipBegin; // the declared base mip
    att.depth = a.access != Access::ColorAttachment;
    att.layout = info.layout;
    // Per mip: at version > 0 the mip may still hold nothing (only other mips written).
    const bool hasContent =
        flat.content[flat.contentBegin[a.slot] + att.mip] != kInvalidId || res.initialContent;
    if (a.flags & kAccessClear) {
        att.load = VK_ATTACHMENT_LOAD_OP_CLEAR;
        att.clear = *decl.clear;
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
        const uint32_t state = flat.offsets[a.resource] + att.mip;
        ws.pendingStores.push_back(
            {passIndex, static_cast<uint32_t>(passPlan.attachments.size()), state, passPlan.pass});
        if (flat.readProducer[state] == kUnwatched)
            flat.readProducer[state] = kNothingRead;
    }
    const Extent& e = graph.resources[a.resource].extent;
    passPlan.renderExtent = {std::max(1u, e.width >> att.mip), std::max(1u, e.height >> att.mip)};
    passPlan.attachments.push_back(att);
}

// An access to a resource of a hand-built kind (neither texture nor buffer): the texture
// path as it was written for AccessDecl, whose mip range the records resolve differently
// for a non-texture. Only a hand-built GraphDesc gets here.
void addOtherKindUses(const AccessDecl& a, const AccessInfo& info, PassId p, const Flat& flat, Workspace& ws,
                      PassUses& uses) {
    const ResourceId r = a.resource;
    const uint32_t first = flat.offsets[r];
    const uint32_t mips = flat.offsets[r + 1] - first;
    const uint32_t base = mips == 1 && a.range.mipCount != 0 ? 0 : a.range.baseMip;
    const uint32_t end = mips == 1 && a.range.mipCount != 0 ? 1 : mipEnd(a, mips);
    for (uint32_t m = base; m < end; ++m)
        uses.add(first + m, r, info);
    if (!needsContent(a))
        return;
    const PassId* content = versionContent(ws.index, r, a.version);
    for (uint32_t m = base; m < end; ++m)
        if (flat.readProducer[first + m] != kUnwatched && content[m] != kInvalidId && content[m] != p)
            markRead(flat.readProducer, ws.readOverflow, first + m, content[m]);
}

// One pass: merge its accesses per subresource (one pass, one state change), mark the
// content it reads, plan its attachments, then emit its barriers.
void planPass(const PassDecl& pass, PassKind passKind, uint32_t passIndex, const Flat& flat, Workspace& ws,
              CompiledGraph& graph) {
    const PassId p = graph.passes[passIndex].pass;
    const InfoPointers::PassRow infos = kInfoPointers.row(passKind);
    const AccessRecord* const first = flat.records + flat.passBegin[p];
    const AccessRecord* const end = flat.records + flat.passBegin[p + 1];
    PassUses uses(ws, static_cast<std::size_t>(end - first) * flat.maxMips);
    auto& bufferUses = ws.bufferUses;
    bufferUses.clear();
    uint8_t passFlags = 0; // of its texture accesses
    for (const AccessRecord* a = first; a != end; ++a) {
        const ResourceId r = a->resource;
        if (!(a->flags & kAccessTexture)) {
            const ResourceKind kind = flat.facts[r].kind;
            const AccessInfo& info = infoOf(infos, a->access, kind);
            if (kind != ResourceKind::Buffer) {
                addOtherKindUses(pass.accesses[a - first], info, p, flat, ws, uses);
                continue;
            }
            Use& u = findOrAddBuffer(bufferUses, r);
            u.stage |= info.stage;
            u.access |= info.access;
            u.write |= info.write;
            continue;
        }
        const AccessInfo& info = *infos[static_cast<uint8_t>(a->access)][0];
        passFlags |= a->flags;
        const uint32_t base = flat.offsets[r];
        // Every read of a watched mip marks whose content it sees (markContentRead).
        const bool needs = (a->flags & kAccessNeedsContent) != 0;
        for (uint32_t m = a->mipBegin; m < a->mipEnd; ++m) {
            const uint32_t state = base + m;
            uses.add(state, r, info);
            markContentRead(flat, ws.readOverflow, *a, state, m, p, needs);
        }
    }
    if ((passFlags & kAccessAttachment) && passKind == PassKind::Graphics)
        addAttachments(pass, infos, first, end, passIndex, flat, ws, graph);
    uses.sort();
    BarrierBatch& barriers = graph.passes[passIndex].barriers;
    // Only a barrier of the same resource can merge with the one before it: most skip
    // the comparison.
    ResourceId lastResource = barriers.images.empty() ? kInvalidId : barriers.images.back().resource;
    for (uint32_t k = 0; k < uses.count;) {
        const uint64_t key = uses.uses[k].key;
        const auto state = static_cast<uint32_t>(key >> 32);
        const AccessInfo& firstInfo = *uses.uses[k].info;
        Use use{firstInfo.stage, firstInfo.access, firstInfo.layout, firstInfo.write};
        // Equal states are adjacent, in access order: the last access's layout wins.
        for (++k; uses.uses[k].key == key; ++k) {
            const AccessInfo& info = *uses.uses[k].info;
            use.stage |= info.stage;
            use.access |= info.access;
            use.layout = info.layout;
            use.write |= info.write;
        }
        ImageBarrier b;
        if (transition(flat.states[state], use, b)) {
            b.resource = static_cast<ResourceId>(key);
            b.baseMip = state - flat.offsets[b.resource];
            if (b.resource == lastResource)
                appendMerged(barriers.images, b);
            else
                barriers.images.push_back(b);
            lastResource = b.resource;
        }
    }
    for (const auto& [r, use] : bufferUses) {
        BufferBarrier b;
        if (bufferTransition(flat.states[flat.offsets[r]], use, b)) {
            b.resource = r;
            barriers.buffers.push_back(b);
        }
    }
    for (ImageBarrier& b : barriers.images) // merged: the waits go in now
        addAliasWait(b, flat.waits[b.resource]);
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

} // namespace

// Attachments of a graphics pass, in access order (validation allows them there only).
void addAttachments(const PassDecl& pass, InfoPointers::PassRow infos, const AccessRecord* first,
                    const AccessRecord* end, uint32_t passIndex, const Flat& flat, Workspace& ws,
                    CompiledGraph& graph) {
    for (const AccessRecord* a = first; a != end; ++a)
        if (a->flags & kAccessAttachment)
            addAttachment(*a, pass.accesses[a - first], *infos[static_cast<uint8_t>(a->access)][0], passIndex,
                          flat, ws, graph);
}

void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    initialBarrierStates(desc, ws);
    ws.readOverflow.clear();
    ws.pendingStores.clear();
    const GraphIndex& index = ws.index;
    const Flat flat{ws.facts.data(),           ws.stateOffset.data(),
                    ws.states.data(),          ws.readProducer.data(),
                    index.accesses.data(),     index.passBegin.data(),
                    index.contentBegin.data(), index.content.data(),
                    ws.waits.data(),           ws.maxMips};
    const auto passCount = static_cast<uint32_t>(graph.passes.size());
    const uint8_t* const passShape = ws.passShape.data();
    std::size_t nextAliasedBuffer = 0;
    const PassId* const executionOrder = ws.executionOrder.data();
    for (uint32_t i = 0; i < passCount; ++i) {
        // The pass's plan, emptied in place (its vectors keep their storage): order() left
        // only the pass ids, so each PassPlan is written once, here.
        PassPlan& plan = graph.passes[i];
        const PassId p = executionOrder[i];
        plan.pass = p;
        plan.barriers.images.clear();
        plan.barriers.buffers.clear();
        plan.attachments.clear();
        plan.renderExtent = {};
        // Its accesses are read only for a clear value or a hand-built resource kind; the
        // kind comes from planLifetimes' byte (the declared one, clamped).
        const PassDecl& pass = desc.passes[p];
        const uint8_t shape = passShape[p];
        const auto kind = static_cast<PassKind>(shape >> 1);
        if (shape & kPassSingleUse) // it relies on the empty plan above
            planSingleUsePass(pass, kind, i, flat, ws, graph);
        else
            planPass(pass, kind, i, flat, ws, graph);
        if (!ws.aliasedBuffers.empty()) // a buffer memory plan's waits (most frames: none)
            addBufferAliasWaits(desc, i, ws, graph, nextAliasedBuffer);
    }
    settleStores(ws, graph);
    planFinalBarriers(desc, ws, graph);
}

} // namespace glint::graph::detail
