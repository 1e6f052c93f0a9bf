#include "graph/compiler.h"

#include "graph/detail/compile_phases.h"
#include "graph/detail/texture_scale.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

namespace glint::graph {

uint32_t CompiledGraph::orderOf(PassId pass) const {
    for (uint32_t i = 0; i < passes.size(); ++i)
        if (passes[i].pass == pass)
            return i;
    return kInvalidId;
}

Extent textureExtent(const GraphDesc& desc, const ResourceDecl& r) {
    if (r.imported)
        return r.importedExtent;
    const TextureSize& s = r.texture.size;
    if (s.mode == TextureSize::Mode::Absolute)
        return {s.width, s.height};
    return {detail::scaledDimension(desc.outputExtent.width, s.scaleX),
            detail::scaledDimension(desc.outputExtent.height, s.scaleY)};
}

uint32_t textureMips(const GraphDesc& desc, const ResourceDecl& r) {
    if (r.imported)
        return r.importedMips;
    if (r.texture.mipLevels != kAllMips)
        return r.texture.mipLevels;
    return textureMips(r, textureExtent(desc, r));
}

uint32_t textureMips(const ResourceDecl& r, Extent e) {
    if (r.imported)
        return r.importedMips;
    if (r.texture.mipLevels != kAllMips)
        return r.texture.mipLevels;
    return static_cast<uint32_t>(std::bit_width(std::max(e.width, e.height)));
}

namespace {

class PhaseClock {
public:
    PhaseClock(bool on) : on_(on) {
        if (on_)
            last_ = std::chrono::steady_clock::now();
    }
    void lap(double& into) {
        if (!on_)
            return;
        const auto now = std::chrono::steady_clock::now();
        into = std::chrono::duration<double, std::micro>(now - last_).count();
        last_ = now;
    }

private:
    bool on_;
    std::chrono::steady_clock::time_point last_;
};

} // namespace

GraphCompiler::GraphCompiler() : workspace_(std::make_unique<detail::Workspace>()) {}
GraphCompiler::~GraphCompiler() = default;
GraphCompiler::GraphCompiler(GraphCompiler&&) noexcept = default;
GraphCompiler& GraphCompiler::operator=(GraphCompiler&&) noexcept = default;

void GraphCompiler::compile(const GraphDesc& desc, const CompileOptions& options,
                            const RequirementsFn& requirements, CompiledGraph& out) {
    detail::Workspace& ws = *workspace_;
    PhaseClock clock(timePhases);
    detail::validate(desc, ws);
    clock.lap(times_.validate);
    detail::cull(desc, ws, out.culled);
    clock.lap(times_.cull);
    detail::order(desc, ws, out.culled, out);
    clock.lap(times_.order);
    detail::planLifetimes(desc, ws, out);
    clock.lap(times_.lifetimes);
    // Memory before barriers: the barriers that hand memory from one resident to the next
    // carry the memory plan's waits as they are made (compile_barrier_alias.cpp).
    detail::planMemory(desc, options, requirements, ws, out);
    clock.lap(times_.memory);
    detail::planBarriers(desc, ws, out);
    clock.lap(times_.barriers);
}

CompiledGraph compileGraph(const GraphDesc& desc, const CompileOptions& options,
                           const RequirementsFn& requirements) {
    GraphCompiler compiler;
    CompiledGraph graph;
    compiler.compile(desc, options, requirements, graph);
    return graph;
}

} // namespace glint::graph
