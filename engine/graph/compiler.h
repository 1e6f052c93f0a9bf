#pragma once
// The graph compiler: plain data in (GraphDesc), plan out (CompiledGraph), no Vulkan
// calls. Its phases run in this order, each in its own file:
//   validate -> cull -> order -> lifetimes -> barrier plan -> memory plan
#include "core/error.h"
#include "graph/compiled_graph.h"
#include "graph/graph_desc.h"

#include <functional>

namespace glint::graph {

// Every compile error names the pass and resource involved.
class GraphError : public Error {
public:
    using Error::Error;
};

struct CompileOptions {
    bool aliasing = true; // off: every transient resource gets memory of its own (debugging)
};

// Asked once per transient resource, after usage flags and extent are known.
using RequirementsFn =
    std::function<MemoryRequirements(ResourceId, const ResourceDecl&, const ResourcePlan&)>;

CompiledGraph compileGraph(const GraphDesc& desc, const CompileOptions& options,
                           const RequirementsFn& requirements);

// Extent and mip count of a texture as the graph will create it.
Extent textureExtent(const GraphDesc& desc, const ResourceDecl& resource);
uint32_t textureMips(const GraphDesc& desc, const ResourceDecl& resource);

} // namespace glint::graph
