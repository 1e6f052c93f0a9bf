#pragma once
// A structural hash of everything a compiled plan depends on: every field of every
// declaration and the compile options. GraphExecutor reuses its plan (and the physical
// resources behind it) while a frame's key equals the last frame's, instead of compiling
// again. 64 bits: two different graphs share a key with probability about 2^-64 per frame.
#include "graph/compiler.h"
#include "graph/graph_desc.h"

#include <cstdint>

namespace glint::graph {

uint64_t planKey(const GraphDesc& desc, const CompileOptions& options);

} // namespace glint::graph
