#include "gbuffer/gbuffer_pass.h"

#include "common/formats.h"

namespace glint::passes {

using namespace graph;

GBufferPass::GBufferPass(gpu::Context& context)
    : pipeline_(context,
                scenePipelineDesc("gbuffer.frag", {kAlbedoFormat, kMaterialFormat, kNormalMaskFormat})) {}

GBufferPass::Outputs GBufferPass::addTo(RenderGraph& graph, const SceneInputs& inputs) const {
    Outputs out;
    out.albedo = graph.createTexture("gbuffer-albedo", {kAlbedoFormat});
    out.material = graph.createTexture("gbuffer-material", {kMaterialFormat});
    out.normalMask = graph.createTexture("normal-mask", {kNormalMaskFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    graph.addPass(
        "gbuffer", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(inputs.frameUniforms, Access::UniformRead);
            out.albedo = b.colorAttachment(out.albedo, ClearValue::rgba(0, 0, 0, 0));
            out.material = b.colorAttachment(out.material, ClearValue::rgba(0, 0, 0, 0));
            out.normalMask =
                b.colorAttachment(out.normalMask, ClearValue::rgba(0, 0, 0, 0)); // mask 0: no SSR
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [this, &scene = inputs.scene, uniforms = inputs.frameUniforms](PassContext& ctx) {
            drawScene(ctx, scene, pipeline_, ctx.buffer(uniforms));
        });
    return out;
}

} // namespace glint::passes
