#pragma once
#include "graph/compiler.h"
#include "graph/render_graph.h"

#include <cstdint>

namespace glint::bench {

// A frame-like graph: every pass writes one or two new textures and samples up to
// `fanIn` outputs of the last 16 passes (what real frames look like: short-range
// dependencies, a few long ones); one pass in eight is a graphics pass; the last pass
// writes the imported output. Deterministic for a given random-number seed value.
graph::RenderGraph syntheticGraph(uint32_t passes, uint32_t fanIn, uint32_t seed);

// Fake memory requirements for compile-only runs (no device).
graph::MemoryRequirements syntheticRequirements(graph::ResourceId, const graph::ResourceDecl& decl,
                                                const graph::ResourcePlan& plan);

} // namespace glint::bench
