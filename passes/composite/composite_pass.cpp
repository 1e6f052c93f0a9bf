#include "composite/composite_pass.h"

#include "common/formats.h"
#include "common/frame_entries.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

namespace {
gpu::GraphicsPipelineDesc compositePipeline() {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "composite.frag";
    d.colorFormats = {kOutputFormat};
    return d;
}
} // namespace

CompositePass::CompositePass(gpu::Context& context) : pipeline_(context, compositePipeline()) {}

CompositePass::Outputs CompositePass::addTo(RenderGraph& graph, const Inputs& in,
                                            const CompositeSettings& settings,
                                            const std::string& name) const {
    Outputs out{.target = in.target};
    graph.addPass(
        name, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(in.color);
            out.target = b.colorAttachment(out.target);
        },
        [this, color = in.color, settings](PassContext& ctx) {
            ctx.bindPipeline(pipeline_).bind("hdrTexture", color).pushConstants(settings).commit();
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
        });
    return out;
}

CompositePass::Outputs CompositePass::addTo(RenderGraph& graph, Blackboard& bb,
                                            const CompositeSettings& settings) const {
    const Outputs out = addTo(
        graph, {.color = bb.get(kColor, "composite"), .target = bb.get(kOutput, "composite")}, settings);
    bb.put(kOutput, out.target, "composite");
    return out;
}

} // namespace glint::passes
