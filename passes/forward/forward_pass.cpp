#include "forward/forward_pass.h"

#include "common/formats.h"
#include "gpu/context.h"
#include "scene/frame_uniforms.h"

namespace glint::passes {

using namespace graph;

namespace {
// A full-screen triangle under everything: no depth test or write, the scene draws over it.
gpu::GraphicsPipelineDesc skyPipeline() {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "sky.frag";
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}};
    d.colorFormats = {kSceneColorFormat, kSpecularFormat};
    d.depthFormat = kDepthFormat;
    return d;
}
} // namespace

ForwardPass::ForwardPass(gpu::Context& context)
    : sky_(context, skyPipeline()),
      pipeline_(context, scenePipelineDesc("forward.frag", {kSceneColorFormat, kSpecularFormat})) {}

ForwardPass::Outputs ForwardPass::addTo(RenderGraph& graph, const SceneInputs& inputs) const {
    Outputs out;
    out.color = graph.createTexture("scene-color", {kSceneColorFormat});
    out.specular = graph.createTexture("specular", {kSpecularFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    graph.addPass(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(inputs.frameUniforms, Access::UniformRead);
            out.color = b.colorAttachment(out.color); // the sky covers every pixel
            out.specular = b.colorAttachment(out.specular);
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [this, &scene = inputs.scene, uniforms = inputs.frameUniforms](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, sky_.handle());
            gpu::DescriptorWriter()
                .uniformBuffer(0, ctx.buffer(uniforms), 0, sizeof(scene::FrameUniforms))
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, sky_.layout());
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
            drawScene(ctx, scene, pipeline_, ctx.buffer(uniforms));
        });
    return out;
}

} // namespace glint::passes
