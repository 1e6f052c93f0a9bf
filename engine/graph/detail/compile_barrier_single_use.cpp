// Phase 5, the barrier plan's path for a pass that names each resource once (most passes;
// planLifetimes marks them in ws.passShape): every subresource has one use, so nothing
// merges and the states are independent. The uses are applied in access order, without
// collecting and sorting them as compile_barriers.cpp does, and only the barriers that
// come out are put in the (resource, mip) order the general path emits: fewer, and mostly
// in order already. The outputs are the general path's.
#include "graph/detail/barrier_state.h"

namespace glint::graph::detail {

void planSingleUsePass(const PassDecl& pass, PassKind passKind, uint32_t passIndex, const Flat& flat,
                       Workspace& ws, CompiledGraph& graph) {
    const InfoPointers::PassRow infos = kInfoPointers.row(passKind);
    const PassId p = graph.passes[passIndex].pass;
    const AccessRecord* const first = flat.records + flat.passBegin[p];
    const AccessRecord* const end = flat.records + flat.passBegin[p + 1];
    BarrierBatch& barriers = graph.passes[passIndex].barriers;
    std::vector<ImageBarrier>& images = barriers.images;
    uint8_t passFlags = 0; // of its texture accesses
    // Whether the barriers come out in (resource, mip) order already (1 + that pair's key
    // of the last one): then the sort below, whose loops are mispredicted, is skipped.
    uint64_t lastKey = 0;
    bool inOrder = true;
    ResourceId lastResource = kInvalidId; // of the last barrier; order() left `images` empty
    for (const AccessRecord* a = first; a != end; ++a) {
        const ResourceId r = a->resource;
        if (!(a->flags & kAccessTexture)) { // a buffer: a single-use pass has no other kind
            const AccessInfo& info = infoOf(infos, a->access, ResourceKind::Buffer);
            BufferBarrier b;
            if (bufferTransition(flat.states[flat.offsets[r]], {info.stage, info.access, {}, info.write},
                                 b)) {
                b.resource = r;
                barriers.buffers.push_back(b);
            }
            continue;
        }
        const AccessInfo& info = *infos[static_cast<uint8_t>(a->access)][0];
        passFlags |= a->flags;
        const uint32_t base = flat.offsets[r];
        const bool needs = (a->flags & kAccessNeedsContent) != 0;
        // One mip: its barrier merges with none (no other access names the resource), so
        // the alias wait goes in at once. Several: once their merging is done, below.
        const bool oneMip = a->mipEnd - a->mipBegin == 1;
        const std::size_t accessBarriers = images.size();
        for (uint32_t m = a->mipBegin; m < a->mipEnd; ++m) {
            const uint32_t state = base + m;
            markContentRead(flat, ws.readOverflow, *a, state, m, p, needs);
            ImageBarrier b;
            if (transition(flat.states[state], {info.stage, info.access, info.layout, info.write}, b)) {
                b.resource = r;
                b.baseMip = m;
                if (oneMip)
                    addAliasWait(b, flat.waits[r]);
                // The mips of one access come in order: merge as the general path does.
                // (Tested on a register, not images.empty(): the first barrier of a pass
                // would make that test a mispredicted branch.)
                if (r == lastResource)
                    appendMerged(images, b);
                else
                    images.push_back(b);
                lastResource = r;
                const uint64_t key = (uint64_t{r} << 32 | m) + 1;
                inOrder &= key > lastKey;
                lastKey = key;
            }
        }
        if (!oneMip)
            for (std::size_t k = accessBarriers; k < images.size(); ++k)
                addAliasWait(images[k], flat.waits[r]);
    }
    if ((passFlags & kAccessAttachment) && passKind == PassKind::Graphics)
        addAttachments(pass, infos, first, end, passIndex, flat, ws, graph);
    if (inOrder)
        return;
    // Insertion sort by (resource, mip): distinct keys, so stable or not is the same.
    for (std::size_t i = 1; i < images.size(); ++i) {
        const ImageBarrier b = images[i];
        std::size_t j = i;
        for (; j > 0 && (images[j - 1].resource > b.resource ||
                         (images[j - 1].resource == b.resource && images[j - 1].baseMip > b.baseMip));
             --j)
            images[j] = images[j - 1];
        images[j] = b;
    }
}

} // namespace glint::graph::detail
