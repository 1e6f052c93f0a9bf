#pragma once
// Hi-Z pyramid: an R32F min-depth pyramid with the full mip chain, built from the depth
// buffer. By default all levels come from one dispatch (hiz_single_pass.comp); the
// per-level build (one dispatch per level, each level's read and write declared to the
// graph per mip) stays for comparison and as the reference the single pass must match.
#include "common/depth_input.h"
#include "gpu/pipeline.h"
#include "graph/blackboard.h"
#include "graph/render_graph.h"

namespace glint::passes {

constexpr VkFormat kHiZFormat = VK_FORMAT_R32_SFLOAT;

enum class HiZBuild { SingleDispatch, PerLevel };

const char* hiZBuildName(HiZBuild build);

struct HiZSettings {
    DepthConvention convention = DepthConvention::Standard; // of the depth input
    HiZBuild build = HiZBuild::SingleDispatch;
};

class HiZPass {
public:
    struct Inputs {
        // D32, D24S8 or D16 (or R32F), sampled through a depth-only view.
        graph::TextureHandle depth;
    };
    struct Outputs {
        // Every mip written, always in the standard depth convention (near 0, far 1; a
        // reversed-Z depth buffer is flipped into level 0), as the SSR tracers expect.
        graph::TextureHandle pyramid;
    };

    explicit HiZPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const HiZSettings& settings = {}) const;
    // Inputs kDepth; publishes kHiZ.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard,
                  const HiZSettings& settings = {}) const;

private:
    graph::TextureHandle addSingleDispatch(graph::RenderGraph& graph, graph::TextureHandle depth,
                                           graph::TextureHandle hiz, uint32_t levels, bool reversed) const;
    graph::TextureHandle addPerLevel(graph::RenderGraph& graph, graph::TextureHandle depth,
                                     graph::TextureHandle hiz, uint32_t levels, bool reversed) const;
    gpu::ComputePipeline singlePass_;
    gpu::ComputePipeline singlePassReversed_;
    gpu::ComputePipeline copy_;
    gpu::ComputePipeline copyReversed_;
    gpu::ComputePipeline reduce_;
};

} // namespace glint::passes
