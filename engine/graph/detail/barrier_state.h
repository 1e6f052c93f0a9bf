#pragma once
// Internal: what the barrier plan's files share: compile_barriers.cpp, the walk over the
// passes; compile_barrier_single_use.cpp, its path for passes that name each resource once;
// compile_barrier_boundary.cpp, the states that come from and go to outside the frame.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_workspace.h"

#include <vector>

namespace glint::graph::detail {

// Workspace::readProducer values besides a producer's PassId. A mip is watched from the
// first attachment write whose store op waits for it: only then do reads of it matter.
constexpr PassId kUnwatched = kInvalidId;
constexpr PassId kNothingRead = kInvalidId - 1;
constexpr PassId kSeveralProducers = kInvalidId - 2; // the pairs are in readOverflow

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
extern const InfoPointers kInfoPointers; // compile_barriers.cpp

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
    const StageAccess* waits; // per resource: the memory plan's alias wait (empty for most)
    uint32_t maxMips;         // of any texture: bounds the uses one access adds
};

// A barrier that takes a mip from UNDEFINED is where its memory changes hands: it also
// waits for the memory's earlier residents (`w`, the memory plan's wait of the barrier's
// resource, empty unless an alias successor). Without a branch. Applied to a barrier once
// merging is settled (mips merge only when equal before the wait).
inline void addAliasWait(ImageBarrier& b, const StageAccess& w) {
    const uint64_t first = uint64_t(0) - uint64_t(b.oldLayout == VK_IMAGE_LAYOUT_UNDEFINED);
    b.srcStage |= w.stages & first;
    b.srcAccess |= w.writes & first;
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

// Access `a` of kept pass p names mip m (state `state`): if that mip is watched and the
// access needs its content, p reads the content's producer. A write is stored only if
// some reader, of any version, sees it (not only the next version). The edges order each
// mip's producer before its readers, so a mip is watched before any read that can matter
// to it. Few mips are watched, so the watch is tested first: one rarely taken branch per
// mip instead of one on the access kind.
inline void markContentRead(const Flat& flat, std::vector<std::pair<uint32_t, PassId>>& overflow,
                            const AccessRecord& a, uint32_t state, uint32_t m, PassId p, bool needsContent) {
    if ((flat.readProducer[state] != kUnwatched) & needsContent) {
        const PassId producer = flat.content[flat.contentBegin[a.slot] + m];
        if (producer != kInvalidId && producer != p)
            markRead(flat.readProducer, overflow, state, producer);
    }
}

// Attachments of a graphics pass, in access order (compile_barriers.cpp).
void addAttachments(const PassDecl& pass, InfoPointers::PassRow infos, const AccessRecord* first,
                    const AccessRecord* end, uint32_t passIndex, const Flat& flat, Workspace& ws,
                    CompiledGraph& graph);
// A pass that names each resource once (compile_barrier_single_use.cpp).
void planSingleUsePass(const PassDecl& pass, PassKind passKind, uint32_t passIndex, const Flat& flat,
                       Workspace& ws, CompiledGraph& graph);

// After pass `passIndex`'s barriers are planned: the memory plan's alias waits into its
// buffer barriers, and a barrier of its own for each alias-successor buffer first used
// there that has none (compile_barrier_alias.cpp). `next` walks ws.aliasedBuffers.
void addBufferAliasWaits(const GraphDesc& desc, uint32_t passIndex, Workspace& ws, CompiledGraph& graph,
                         std::size_t& next);

// States for a new compile, readProducer all kUnwatched; their ranges and the boundary
// list (imports and history) are planLifetimes'.
void initialBarrierStates(const GraphDesc& desc, Workspace& ws);
// The final barriers, from the states the walk over the passes left.
void planFinalBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);

} // namespace glint::graph::detail
