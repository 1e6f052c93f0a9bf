#pragma once
// Hi-Z pyramid: an R32F min-depth pyramid with the full mip chain, built from the depth
// buffer by one compute pass per level. Each level's read (mip N-1) and write (mip N) are
// declared to the graph per mip, so the graph places the barriers between levels.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

namespace glint::passes {

constexpr VkFormat kHiZFormat = VK_FORMAT_R32_SFLOAT;

class HiZPass {
public:
    explicit HiZPass(gpu::Context& context);
    // Returns the pyramid (all mips written). `depth` is a D32 depth buffer.
    graph::TextureHandle addTo(graph::RenderGraph& graph, graph::TextureHandle depth) const;

private:
    gpu::ComputePipeline copy_;
    gpu::ComputePipeline reduce_;
};

} // namespace glint::passes
