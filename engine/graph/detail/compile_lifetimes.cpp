// Phase 4: lifetimes. For every resource that a kept pass touches: extent, mips, usage
// flags derived from its accesses, and the first and last pass (in execution order).
// The same walk over the accesses also collects, per resource, the stages and writes of
// all its uses (ws.uses), which the memory plan's alias waits need: one walk instead of two.
//
// The walk reads validate()'s dense access records and folds each into a 32-byte
// LifetimeState of its resource: first use is a minimum, last use a maximum and the rest
// are ORs, so the order of the walk does not matter and no update depends on a branch. For
// a forward graph it is cull()'s walk from the last pass back (traceForward), by pass id;
// otherwise its own over the kept passes, by execution index. The ResourcePlans are then
// written once, in resource order (writePlans).
// On the way it notes the passes that touch each resource once and their kinds
// (ws.passShape), which the barrier plan takes in access order without sorting, and lays out the barrier
// plan's per-resource lists (its states, the boundary resources): the same loop reads those facts.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <utility>

namespace glint::graph::detail {
namespace {

// What one access adds to its resource's LifetimeState: accessInfo() of every (pass kind,
// access, resource kind), each clamped to one "out of range" entry that holds the empty
// answer, so a lookup is an index without a branch. Filled at static initialization, after
// the constinit table it copies.
struct LifetimeInfo {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 writes = 0;
    uint64_t usage = 0; // as LifetimeState::usage
};
struct LifetimeTable {
    static constexpr std::size_t kKinds = kResourceKindCount + 1;
    static constexpr std::size_t kAccesses = kAccessCount + 1;
    LifetimeInfo entries[kPassKindCount + 1][kAccesses * kKinds];

    LifetimeTable() {
        for (std::size_t p = 0; p <= kPassKindCount; ++p)
            for (std::size_t a = 0; a < kAccesses; ++a)
                for (std::size_t r = 0; r < kKinds; ++r) {
                    const AccessInfo& info = accessInfo(static_cast<Access>(a), static_cast<PassKind>(p),
                                                        static_cast<ResourceKind>(r));
                    entries[p][a * kKinds + r] = {info.stage, info.access & kWriteAccessBits,
                                                  info.imageUsage | uint64_t{info.bufferUsage} << 32};
                }
    }
    // Row of a pass kind: one past the enum's for a hand-built value.
    static unsigned passColumn(PassKind pass) {
        return std::min(static_cast<unsigned>(pass), static_cast<unsigned>(kPassKindCount));
    }
    // Column of (access, resource kind) in a row.
    static std::size_t column(Access access, std::size_t kind) {
        return std::min(static_cast<std::size_t>(access), kAccessCount) * kKinds + kind;
    }
    static std::size_t kindColumn(ResourceKind kind) {
        return std::min(static_cast<std::size_t>(static_cast<unsigned>(kind)), kResourceKindCount);
    }
};
const LifetimeTable kLifetimeTable;

// Leaves ws.lifetimes with one state per resource, every one as new. The per-resource loop
// of planLifetimes leaves them so for the next compile; only a compile that stopped between
// the walk and that loop needs them reset.
void prepareStates(Workspace& ws, std::size_t resourceCount) {
    if (!ws.lifetimesClean)
        ws.lifetimes.assign(resourceCount, LifetimeState{});
    else
        ws.lifetimes.resize(resourceCount);
    ws.lifetimesClean = false;
}

// Per pass p, at execIndex[p + 1], its execution index (kInvalidId: culled), for a
// graph that is not forward (cull() numbers a forward graph's passes itself).
void indexExecution(const GraphDesc& desc, Workspace& ws) {
    const std::size_t passCount = desc.passes.size();
    ws.execIndex.resize(passCount + 1);
    uint32_t* const execIndex = ws.execIndex.data();
    execIndex[0] = kInvalidId;
    std::fill(execIndex + 1, execIndex + passCount + 1, kInvalidId);
    for (uint32_t i = 0; i < ws.executionOrder.size(); ++i)
        execIndex[ws.executionOrder[i] + 1] = i;
}

// One access folded into its resource's state, for both walks (traceKept, traceForward):
// its answer from the pass kind's row (a texture; else a buffer or a hand-built kind, which
// gets the empty answer), the uses [first, end) and what the access adds. Returns the
// resource kind's column, which says whether it is of a hand-built kind (> 1).
inline std::size_t foldAccess(const AccessRecord& a, const LifetimeInfo* row, const ResourceFacts* facts,
                              LifetimeState& l, uint32_t first, uint32_t end) {
    const std::size_t kind =
        (a.flags & kAccessTexture) ? 0 : LifetimeTable::kindColumn(facts[a.resource].kind);
    const LifetimeInfo& info = row[LifetimeTable::column(a.access, kind)];
    l.firstUse = std::min(l.firstUse, first);
    l.endUse = std::max(l.endUse, end);
    l.usage |= info.usage;
    l.stages |= info.stages;
    l.writes |= info.writes;
    return kind;
}

// planLifetimes' walk of a graph that is not forward: its kept passes, by execution index.
void traceKept(const GraphDesc& desc, Workspace& ws) {
    const GraphIndex& index = ws.index;
    const std::size_t passCount = desc.passes.size();
    prepareStates(ws, desc.resources.size());
    LifetimeState* const life = ws.lifetimes.data();
    const ResourceFacts* const facts = ws.facts.data();
    const uint32_t* const execIndex = ws.execIndex.data() + 1;
    const uint32_t* const passBegin = index.passBegin.data();
    const AccessRecord* const records = index.accesses.data();
    ws.passShape.resize(passCount);
    uint8_t* const passShape = ws.passShape.data();
    for (PassId p = 0; p < passCount; ++p) {
        const uint32_t at = execIndex[p];
        if (at == kInvalidId)
            continue;
        // Whether some resource comes twice in the pass (its last use is this pass already:
        // only this pass has execution index `at`), or is of a hand-built kind.
        bool repeats = false;
        // The declared kind, not the record's byte: a hand-built kind past 255 would wrap there.
        const unsigned passKind = LifetimeTable::passColumn(desc.passes[p].kind);
        const LifetimeInfo* const row = kLifetimeTable.entries[passKind];
        for (const AccessRecord *a = records + passBegin[p], *end = records + passBegin[p + 1]; a != end;
             ++a) {
            LifetimeState& l = life[a->resource];
            const bool again = l.endUse == at + 1; // before this access's fold
            repeats |= again | (foldAccess(*a, row, facts, l, at, at + 1) > 1);
        }
        passShape[p] = static_cast<uint8_t>((repeats ? 0 : kPassSingleUse) | passKind << 1);
    }
}

// The ResourcePlans from the states (see planLifetimes); kPassIds: the states hold pass ids
// (traceForward), mapped to execution indices here, once per resource instead of per access.
template <bool kPassIds> void writePlans(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);

} // namespace

void traceForward(const GraphDesc& desc, Workspace& ws, uint8_t* kept) {
    const GraphIndex& index = ws.index;
    const std::size_t passCount = desc.passes.size();
    prepareStates(ws, desc.resources.size());
    ws.lifetimesTraced = true;
    LifetimeState* const life = ws.lifetimes.data();
    const ResourceFacts* const facts = ws.facts.data();
    const uint32_t* const passBegin = index.passBegin.data();
    const AccessRecord* const records = index.accesses.data();
    const uint32_t* const contentBegin = index.contentBegin.data();
    const PassId* const content = index.content.data();
    ws.passShape.resize(passCount);
    uint8_t* const passShape = ws.passShape.data();
    // From the last pass back, without data-dependent branches: a 10,000-pass graph is too
    // long for the branch predictor to learn which passes are kept and which accesses need
    // content, and a wrong guess costs more than the work it skips. Every pass that reads a
    // pass's output comes after it (GraphIndex::forward), so whether pass p is kept is known
    // when the walk reaches it; a culled pass ORs 0 into its producers and adds nothing to the
    // lifetimes (no first or last use, the empty row). One walk over the records instead of two: at 10,000
    // passes they do not stay in the core's caches from cull() to planLifetimes().
    for (PassId p = static_cast<PassId>(passCount); p-- > 0;) {
        const uint32_t keptNow = kept[p + 1];
        const uint32_t keep = 0u - keptNow;
        const uint32_t first = p | ~keep;    // kInvalidId for a culled pass: no minimum
        const uint32_t end = (p + 1) & keep; // 0 for a culled pass: no maximum
        // The declared kind, not the record's byte: a hand-built kind past 255 would wrap there.
        const unsigned passKind = LifetimeTable::passColumn(desc.passes[p].kind);
        // A culled pass reads the row of no pass kind, whose answers are all empty.
        const unsigned rowKind = kPassKindCount + ((passKind - kPassKindCount) & keep);
        const LifetimeInfo* const row = kLifetimeTable.entries[rowKind];
        // Whether some resource comes twice in the pass (its first use is this pass already:
        // the walk saw only later passes before), or is of a hand-built kind.
        bool repeats = false;
        for (const AccessRecord *a = records + passBegin[p], *stop = records + passBegin[p + 1]; a != stop;
             ++a) {
            LifetimeState& l = life[a->resource];
            const bool again = l.firstUse == p; // before this access's fold
            repeats |= again | (foldAccess(*a, row, facts, l, first, end) > 1);
            // Everything a kept pass needs stays, per mip: a clear of another mip does not hide
            // its producer. kInvalidId (initial content) lands on the spare byte kept[0].
            const auto need = static_cast<uint8_t>(keptNow & (a->flags / kAccessNeedsContent) & 1);
            const PassId* const mipContent = content + contentBegin[a->slot];
            const uint32_t mipBegin = a->mipBegin;
            if (a->mipEnd == mipBegin + 1) // most accesses name one mip: no loop to set up
                kept[static_cast<uint32_t>(mipContent[mipBegin] + 1u)] |= need;
            else
                for (uint32_t m = mipBegin; m < a->mipEnd; ++m)
                    kept[static_cast<uint32_t>(mipContent[m] + 1u)] |= need;
        }
        passShape[p] = static_cast<uint8_t>((repeats ? 0 : kPassSingleUse) | passKind << 1);
    }
}

void planLifetimes(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    if (ws.lifetimesTraced && ws.index.forward) {
        writePlans<true>(desc, ws, graph);
        return;
    }
    indexExecution(desc, ws);
    traceKept(desc, ws);
    writePlans<false>(desc, ws, graph);
}

namespace {

template <bool kPassIds> void writePlans(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    ws.lifetimesTraced = false;
    const std::size_t resourceCount = desc.resources.size();
    LifetimeState* const life = ws.lifetimes.data();
    const ResourceFacts* const facts = ws.facts.data();
    const GraphIndex& index = ws.index;
    const uint32_t* const execIndex = ws.execIndex.data();
    graph.resources.resize(resourceCount);
    ResourcePlan* const plans = graph.resources.data();
    ws.uses.resize(resourceCount);
    StageAccess* const uses = ws.uses.data();
    ws.boundary.clear();
    const Extent* const extents = index.extents.data();
    const uint32_t* const mips = index.mips.data();
    // indexResources() leaves every plain transient texture's class (resourceClass) equal to
    // its description, and 0 for every other resource.
    const uint16_t* const classOf = ws.resourceClass.data();
    const TextureDesc* const classes = ws.textureClasses.data();
    // The barrier plan's state layout comes out of the same loop: one state per mip of a
    // texture (plan.mipLevels), one per buffer, resource after resource.
    ws.stateOffset.resize(resourceCount + 1);
    uint32_t* const offsets = ws.stateOffset.data();
    uint32_t stateCount = 0;
    uint32_t maxMips = 1;
    for (ResourceId r = 0; r < resourceCount; ++r) {
        // Field by field rather than `plan = ResourcePlan{}`: aliasedAfter keeps its storage,
        // and the memory plan's fields are written here once instead of twice.
        ResourcePlan& plan = plans[r];
        const ResourceFacts& f = facts[r];
        const LifetimeState l = std::exchange(life[r], LifetimeState{});
        plan.imageUsage = static_cast<VkImageUsageFlags>(l.usage);
        plan.bufferUsage = static_cast<VkBufferUsageFlags>(l.usage >> 32);
        if constexpr (kPassIds) {
            // execIndex[0] is kInvalidId: an unused resource (kInvalidId + 1 wraps to 0, and
            // endUse 0) maps to it.
            plan.firstUse = execIndex[static_cast<uint32_t>(l.firstUse + 1u)];
            plan.lastUse = execIndex[l.endUse];
        } else {
            plan.firstUse = l.firstUse;
            plan.lastUse = l.endUse - 1;
        }
        plan.used = plan.firstUse != kInvalidId;
        plan.aliasable = !(f.imported | f.hasHistory | f.isHistory);
        plan.memoryBlock = kInvalidId;
        plan.memoryOffset = 0;
        plan.memorySize = 0;
        plan.aliasedAfter.clear();
        uses[r] = {l.stages, l.writes};
        if (f.kind == ResourceKind::Texture) {
            plan.extent = extents[r];
            plan.mipLevels = mips[r];
            // A plain transient texture has its class's layers: two bytes per resource and
            // a small table instead of a 176-byte ResourceDecl, a cache line per resource at
            // 10,000 passes.
            if (classOf[r] != 0) {
                plan.layers = classes[classOf[r] - 1].layers;
            } else {
                const ResourceDecl& res = desc.resources[r];
                plan.layers = (f.isHistory ? desc.resources[res.historyOf] : res).texture.layers;
            }
        } else {
            plan.extent = Extent{};
            plan.mipLevels = 1;
            plan.layers = 1;
        }
        offsets[r] = stateCount;
        stateCount += plan.mipLevels;
        maxMips = std::max(maxMips, plan.mipLevels);
        // The barrier plan's boundary: states from and to outside the frame. Rare, so one
        // branch for the three flags.
        if (f.imported | f.hasHistory | f.isHistory)
            ws.boundary.push_back(r);
    }
    offsets[resourceCount] = stateCount;
    ws.maxMips = maxMips;
    ws.lifetimesClean = true;
    // The two images of a history pair trade roles, so each needs the other's usage too,
    // plus transfer-dst for the clear that gives the first frame a defined history.
    for (const ResourceId r : ws.boundary) {
        if (!facts[r].isHistory)
            continue;
        const ResourceId current = desc.resources[r].historyOf;
        const VkImageUsageFlags both =
            plans[r].imageUsage | plans[current].imageUsage | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        plans[r].imageUsage = plans[current].imageUsage = both;
    }
}

} // namespace

} // namespace glint::graph::detail
