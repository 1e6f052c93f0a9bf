#pragma once
// Hi-Z pyramid: an R32F min-depth pyramid with the full mip chain, built from the depth
// buffer by one compute pass per level. Each level's read (mip N-1) and write (mip N) are
// declared to the graph per mip, so the graph places the barriers between levels.
#include "common/depth_input.h"
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

namespace glint::passes {

constexpr VkFormat kHiZFormat = VK_FORMAT_R32_SFLOAT;

class HiZPass {
public:
    explicit HiZPass(gpu::Context& context);
    // Returns the pyramid (all mips written), always in the standard depth convention
    // (near 0, far 1; a reversed-Z depth buffer is flipped into level 0), as the SSR
    // tracers expect. `depth` is D32, D24S8 or D16 (or R32F), sampled through a
    // depth-only view.
    graph::TextureHandle addTo(graph::RenderGraph& graph, graph::TextureHandle depth,
                               DepthConvention convention = DepthConvention::Standard) const;

private:
    gpu::ComputePipeline copy_;
    gpu::ComputePipeline copyReversed_;
    gpu::ComputePipeline reduce_;
};

} // namespace glint::passes
