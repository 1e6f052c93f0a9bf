#pragma once
// The depth buffers SSR and Hi-Z accept: D32_SFLOAT, D24_UNORM_S8_UINT, D16_UNORM (sampled
// through a depth-only view), or an R32_SFLOAT copy of depth.
#include "graph/render_graph.h"

#include <string>

namespace glint::passes {

enum class DepthConvention {
    Standard, // near plane at depth 0, far at 1 (VK_COMPARE_OP_LESS)
    Reversed, // near at 1, far at 0 (VK_COMPARE_OP_GREATER): many engines' default
};

// Throws glint::Error naming the pass, the resource and its format when `depth` is not
// one of the accepted formats.
void checkDepthInput(const graph::RenderGraph& graph, graph::TextureHandle depth, const std::string& pass);

} // namespace glint::passes
