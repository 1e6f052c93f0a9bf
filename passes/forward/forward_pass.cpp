#include "forward/forward_pass.h"

#include "common/formats.h"
#include "scene/frame_uniforms.h"

namespace glint::passes {

using namespace graph;

ForwardPass::ForwardPass(gpu::Context& context)
    : pipeline_(context, scenePipelineDesc("forward.frag", {kSceneColorFormat})) {}

ForwardPass::Outputs ForwardPass::addTo(RenderGraph& graph, const SceneInputs& inputs) const {
    Outputs out;
    out.color = graph.createTexture("scene-color", {kSceneColorFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    const glm::vec4 bg = scene::kBackgroundColor; // the deferred lighting pass writes the same
    graph.addPass(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(inputs.frameUniforms, Access::UniformRead);
            out.color = b.colorAttachment(out.color, ClearValue::rgba(bg.r, bg.g, bg.b, bg.a));
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [this, &scene = inputs.scene, uniforms = inputs.frameUniforms](PassContext& ctx) {
            drawScene(ctx, scene, pipeline_, ctx.buffer(uniforms));
        });
    return out;
}

} // namespace glint::passes
