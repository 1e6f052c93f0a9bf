#pragma once
// G-buffer pass: albedo, material (metallic, roughness), world normal + reflection mask
// in one RGBA target (as the article packs it), and D32 depth.
#include "common/scene_geometry.h"
#include "graph/blackboard.h"

namespace glint::passes {

class GBufferPass {
public:
    struct Inputs {
        const scene::SceneGpu* scene = nullptr;
        graph::BufferHandle frameUniforms;
    };
    struct Outputs {
        graph::TextureHandle albedo;
        graph::TextureHandle material;
        graph::TextureHandle normalMask;
        graph::TextureHandle depth;
    };

    explicit GBufferPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs) const;
    // Inputs kScene, kFrameUniforms; publishes kAlbedo, kMaterial, kNormalMask, kDepth.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
