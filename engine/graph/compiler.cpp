#include "graph/compiler.h"

#include "graph/compile_phases.h"

#include <algorithm>
#include <bit>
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
    auto scale = [](uint32_t base, float f) {
        return std::max(1u, static_cast<uint32_t>(std::lround(static_cast<double>(base) * f)));
    };
    return {scale(desc.outputExtent.width, s.scaleX), scale(desc.outputExtent.height, s.scaleY)};
}

uint32_t textureMips(const GraphDesc& desc, const ResourceDecl& r) {
    if (r.imported)
        return r.importedMips;
    if (r.texture.mipLevels != kAllMips)
        return r.texture.mipLevels;
    const Extent e = textureExtent(desc, r);
    return static_cast<uint32_t>(std::bit_width(std::max(e.width, e.height)));
}

CompiledGraph compileGraph(const GraphDesc& desc, const CompileOptions& options,
                           const RequirementsFn& requirements) {
    const detail::GraphIndex index = detail::validate(desc);
    CompiledGraph graph;
    graph.culled = detail::cull(desc, index);
    for (PassId p : detail::order(desc, index, graph.culled)) {
        PassPlan plan;
        plan.pass = p;
        plan.queue = desc.passes[p].queue;
        graph.passes.push_back(std::move(plan));
    }
    detail::planLifetimes(desc, index, graph);
    detail::planBarriers(desc, index, graph);
    detail::planMemory(desc, options, requirements, graph);
    return graph;
}

} // namespace glint::graph
