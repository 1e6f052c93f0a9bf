#pragma once
// G-buffer pass: albedo, material (metallic, roughness), world normal + reflection mask
// in one RGBA target (as the article packs it), and D32 depth.
#include "common/scene_geometry.h"

namespace glint::passes {

class GBufferPass {
public:
    struct Outputs {
        graph::TextureHandle albedo;
        graph::TextureHandle material;
        graph::TextureHandle normalMask;
        graph::TextureHandle depth;
    };

    explicit GBufferPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const SceneInputs& inputs) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
