#pragma once
// The forward pipeline's extra pass: world normal + reflection mask for SSR. It tests
// against the forward pass's depth (read-only, LESS_OR_EQUAL) so only visible surfaces
// are written, with no depth writes of its own. Its cost is the price of forward + SSR.
#include "common/scene_geometry.h"

namespace glint::passes {

class NormalMaskPass {
public:
    explicit NormalMaskPass(gpu::Context& context);
    graph::TextureHandle addTo(graph::RenderGraph& graph, const SceneInputs& inputs,
                               graph::TextureHandle depth) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
