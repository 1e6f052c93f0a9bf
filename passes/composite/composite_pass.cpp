#include "composite/composite_pass.h"

#include "common/formats.h"
#include "gpu/context.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

namespace {
gpu::GraphicsPipelineDesc compositePipeline() {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "composite.frag";
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}};
    d.pushConstantBytes = sizeof(CompositeSettings);
    d.colorFormats = {kOutputFormat};
    return d;
}
} // namespace

CompositePass::CompositePass(gpu::Context& context) : pipeline_(context, compositePipeline()) {}

TextureHandle CompositePass::addTo(RenderGraph& graph, TextureHandle hdr, TextureHandle output,
                                   const CompositeSettings& settings, const std::string& name) const {
    graph.addPass(
        name, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(hdr);
            output = b.colorAttachment(output);
        },
        [this, hdr, settings](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            gpu::DescriptorWriter()
                .sampledImage(0, ctx.view(hdr), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                              VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout());
            vkCmdPushConstants(ctx.cmd(), pipeline_.layout(),
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(settings),
                               &settings);
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
        });
    return output;
}

} // namespace glint::passes
