#pragma once
// Forward pass: shades the scene in one pass (the same model as deferred lighting) into
// HDR scene color and depth. SSR additionally needs the NormalMask pre-pass.
#include "common/scene_geometry.h"

namespace glint::passes {

class ForwardPass {
public:
    struct Outputs {
        graph::TextureHandle color;
        graph::TextureHandle depth;
    };

    explicit ForwardPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const SceneInputs& inputs) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
