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
// the rest.
#include "graph/detail/access_info.h"
#include "graph/detail/barrier_state.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {
namespace {

using Use = MergedUse;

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

// accessInfo() of every (pass kind, access byte, resource kind), as pointers into its
// table: an Access is one byte, so only the resource kind needs a range check here, and
// the pass kind's row is picked once per pass. Filled at static initialization, after
// the constinit table it points into.
struct InfoPointers {
    static constexpr std::size_t kAccessBytes = 256;
    // [pass kind, or kPassKindCount for one out of range][access][resource kind]
    const AccessInfo* entries[kPassKindCount + 1][kAccessBytes][kResourceKindCount];

    InfoPointers() {
        for (std::size_t p = 0; p <= kPassKindCount; ++p)
            for (std::size_t a = 0; a < kAccessBytes; ++a)
                for (std::size_t r = 0; r < kResourceKindCount; ++r)
                    entries[p][a][r] = &accessInfo(static_cast<Access>(a), static_cast<PassKind>(p),
                                                   static_cast<ResourceKind>(r));
    }
    using PassRow = const AccessInfo* const (*)[kResourceKindCount];
    PassRow row(PassKind pass) const {
        const auto p = static_cast<std::size_t>(pass);
        return entries[p < kPassKindCount ? p : kPassKindCount];
    }
};
static_assert(sizeof(Access) == 1);
const InfoPointers kInfoPointers;

// accessInfo(access, pass kind of `row`, resource).
inline const AccessInfo& infoOf(InfoPointers::PassRow row, Access access, ResourceKind resource) {
    const auto r = static_cast<std::size_t>(resource);
    if (r >= kResourceKindCount)
        return accessInfo(access, PassKind::Graphics, resource); // the empty answer
    return *row[static_cast<uint8_t>(access)][r];
}

// The flat per-state arrays and validate()'s records, as raw pointers loaded once per
// compile: vector members would be reloaded after every store the compiler cannot prove
// unrelated.
struct Flat {
    const ResourceFacts* facts;
    const uint32_t* offsets; // first state of each resource
    SyncState* states;
    PassId* readProducer;
    const AccessRecord* records;
    const uint32_t* passBegin;
    const uint32_t* contentBegin; // per version slot, into content
    const PassId* content;
    uint32_t maxMips; // of any texture: bounds the uses one access adds
};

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

// A kept pass reads `producer`'s content of the mip behind `state`.
inline void markRead(PassId* readProducer, std::vector<std::pair<uint32_t, PassId>>& overflow, uint32_t state,
                     PassId producer) {
    PassId& seen = readProducer[state];
    if (seen == producer)
        return;
    if (seen == kNothingRead) {
        seen = producer;
        return;
    }
    if (seen != kSeveralProducers) {
        overflow.push_back({state, seen});
        seen = kSeveralProducers;
    }
    overflow.push_back({state, producer});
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
void planPass(const GraphDesc& desc, uint32_t passIndex, const Flat& flat, Workspace& ws,
              CompiledGraph& graph) {
    const PassId p = graph.passes[passIndex].pass;
    // The declared kind, not the record's byte: a hand-built kind past 255 would wrap there.
    const PassDecl& pass = desc.passes[p];
    const PassKind passKind = pass.kind;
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
        // A write is stored only if some reader, of any version, sees it (not only the
        // next version): every read of a watched mip marks whose content it sees. The
        // edges order each mip's producer before its readers, so a mip is watched before
        // any read that can matter to it. Few mips are watched, so the watch is tested
        // first: one rarely taken branch per mip instead of one on the access kind.
        const bool needs = (a->flags & kAccessNeedsContent) != 0;
        for (uint32_t m = a->mipBegin; m < a->mipEnd; ++m) {
            const uint32_t state = base + m;
            uses.add(state, r, info);
            if ((flat.readProducer[state] != kUnwatched) & needs) {
                const PassId producer = flat.content[flat.contentBegin[a->slot] + m];
                if (producer != kInvalidId && producer != p)
                    markRead(flat.readProducer, ws.readOverflow, state, producer);
            }
        }
    }
    // Attachments: validation allows them in graphics passes only.
    if ((passFlags & kAccessAttachment) && passKind == PassKind::Graphics)
        for (const AccessRecord* a = first; a != end; ++a)
            if (a->flags & kAccessAttachment)
                addAttachment(*a, pass.accesses[a - first], *infos[static_cast<uint8_t>(a->access)][0],
                              passIndex, flat, ws, graph);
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

void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    initialBarrierStates(desc, ws);
    ws.readOverflow.clear();
    ws.pendingStores.clear();
    const GraphIndex& index = ws.index;
    const Flat flat{ws.facts.data(),           ws.stateOffset.data(), ws.states.data(),
                    ws.readProducer.data(),    index.accesses.data(), index.passBegin.data(),
                    index.contentBegin.data(), index.content.data(),  ws.maxMips};
    const auto passCount = static_cast<uint32_t>(graph.passes.size());
    for (uint32_t i = 0; i < passCount; ++i)
        planPass(desc, i, flat, ws, graph);
    settleStores(ws, graph);
    planFinalBarriers(desc, ws, graph);
}

} // namespace glint::graph::detail
