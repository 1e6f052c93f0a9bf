#pragma once
// The graph compiler: plain data in (GraphDesc), plan out (CompiledGraph), no Vulkan
// calls. Its phases live in graph/detail/ (internal, never installed) and run in this order:
//   validate (compile_validate.cpp; its declaration and content checks in
//   compile_declarations.cpp and compile_content.cpp) -> cull and order (both in
//   compile_cull_order.cpp) -> lifetimes (compile_lifetimes.cpp) -> memory plan
//   (compile_memory.cpp) -> barrier plan (compile_barriers.cpp, with the memory plan's
//   alias waits: compile_barrier_alias.cpp)
#include "core/error.h"
#include "graph/compiled_graph.h"
#include "graph/graph_desc.h"

#include <functional>
#include <memory>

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

namespace detail {
struct Workspace;
}

// Wall time of each phase of the last compile, in microseconds (GraphCompiler::timePhases).
struct CompilePhaseTimes {
    double validate = 0, cull = 0, order = 0, lifetimes = 0, barriers = 0, memory = 0;
};

// A compiler that keeps its working storage: engines compile their frame graph every frame,
// and after the first frame a graph of the same shape compiles into the same CompiledGraph
// without heap allocations (the executor holds one). Not thread-safe; one per thread.
class GraphCompiler {
public:
    GraphCompiler();
    ~GraphCompiler();
    GraphCompiler(GraphCompiler&&) noexcept;
    GraphCompiler& operator=(GraphCompiler&&) noexcept;

    // Compiles into `out`, reusing its storage. Throws GraphError like compileGraph; `out`
    // is then unspecified (the next compile rebuilds it whole).
    void compile(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                 CompiledGraph& out);

    bool timePhases = false; // measure phaseTimes() (two clock reads per phase)
    const CompilePhaseTimes& phaseTimes() const { return times_; }

private:
    std::unique_ptr<detail::Workspace> workspace_;
    CompilePhaseTimes times_;
};

// One compile with fresh storage (tests, tools, one-off plans).
CompiledGraph compileGraph(const GraphDesc& desc, const CompileOptions& options,
                           const RequirementsFn& requirements);

// Extent and mip count of a texture as the graph will create it.
Extent textureExtent(const GraphDesc& desc, const ResourceDecl& resource);
uint32_t textureMips(const GraphDesc& desc, const ResourceDecl& resource);
// The same for a texture whose textureExtent() is already known to be `extent`.
uint32_t textureMips(const ResourceDecl& resource, Extent extent);

} // namespace glint::graph
