#pragma once
// Forward pass: draws the environment as background, then shades the scene (the same
// model as deferred lighting) into HDR scene color, the environment specular weight +
// roughness (for SSR's composite) and depth. SSR additionally needs the NormalMask
// pre-pass.
#include "common/scene_geometry.h"

namespace glint::passes {

class ForwardPass {
public:
    struct Outputs {
        graph::TextureHandle color;
        graph::TextureHandle specular; // kSpecularFormat
        graph::TextureHandle depth;
    };

    explicit ForwardPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const SceneInputs& inputs) const;

private:
    gpu::GraphicsPipeline sky_;
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
