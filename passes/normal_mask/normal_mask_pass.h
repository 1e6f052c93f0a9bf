#pragma once
// The forward pipeline's extra pass: world normal + reflection mask for SSR. It tests
// against the forward pass's depth (read-only, LESS_OR_EQUAL) so only visible surfaces
// are written, with no depth writes of its own. Its cost is the price of forward + SSR.
#include "common/scene_geometry.h"
#include "graph/blackboard.h"

namespace glint::passes {

class NormalMaskPass {
public:
    struct Inputs {
        const scene::SceneGpu* scene = nullptr;
        graph::BufferHandle frameUniforms;
        graph::TextureHandle depth;
    };
    struct Outputs {
        graph::TextureHandle normalMask;
    };

    explicit NormalMaskPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs) const;
    // Inputs kScene, kFrameUniforms, kDepth; publishes kNormalMask.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
