#pragma once
// Internal: what the barrier plan's two files (compile_barriers.cpp, the walk over the
// passes; compile_barrier_boundary.cpp, the states that come from and go to outside the
// frame) share.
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

// States and their ranges for a new compile, readProducer all kUnwatched; the boundary
// list (imports and history) is planLifetimes'.
void initialBarrierStates(const GraphDesc& desc, Workspace& ws);
// The final barriers, from the states the walk over the passes left.
void planFinalBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);

} // namespace glint::graph::detail
