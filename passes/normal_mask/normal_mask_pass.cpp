#include "normal_mask/normal_mask_pass.h"

#include "common/formats.h"

namespace glint::passes {

using namespace graph;

namespace {
gpu::GraphicsPipelineDesc normalMaskPipeline() {
    gpu::GraphicsPipelineDesc d = scenePipelineDesc("normal_mask.frag", {kNormalMaskFormat});
    d.depthWrite = false;
    d.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL; // scene.vert is invariant: same depth as forward
    return d;
}
} // namespace

NormalMaskPass::NormalMaskPass(gpu::Context& context) : pipeline_(context, normalMaskPipeline()) {}

TextureHandle NormalMaskPass::addTo(RenderGraph& graph, const SceneInputs& inputs,
                                    TextureHandle depth) const {
    TextureHandle normalMask = graph.createTexture("normal-mask", {kNormalMaskFormat});
    graph.addPass(
        "normal-mask", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(inputs.frameUniforms, Access::UniformRead);
            b.depthReadOnly(depth);
            normalMask = b.colorAttachment(normalMask, ClearValue::rgba(0, 0, 0, 0)); // mask 0: no SSR
        },
        [this, &scene = inputs.scene, uniforms = inputs.frameUniforms](PassContext& ctx) {
            drawScene(ctx, scene, pipeline_, ctx.buffer(uniforms));
        });
    return normalMask;
}

} // namespace glint::passes
