#include "vignette/vignette_pass.h"

#include "common/formats.h"
#include "core/error.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

VignettePass::VignettePass(gpu::Context& context) : pipeline_(context, "vignette.comp") {}

VignettePass::Outputs VignettePass::addTo(RenderGraph& graph, const Inputs& in,
                                          const VignetteSettings& settings) const {
    if (!(settings.strength >= 0 && settings.strength <= 1 && settings.radius >= 0 && settings.radius < 1))
        throw Error("vignette pass: strength must be within [0, 1] and radius within [0, 1)"); // NaN too
    Outputs out{.color = graph.createTexture("vignette", {kSceneColorFormat})};
    graph.addPass(
        "vignette", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.color);
            out.color = b.writeStorage(out.color);
        },
        [this, in, out, settings](PassContext& ctx) {
            ctx.bindPipeline(pipeline_)
                .bind("colorTexture", in.color)
                .bind("outputImage", out.color)
                .pushConstants(settings)
                .commit();
            const Extent e = ctx.extent(out.color);
            vkCmdDispatch(ctx.cmd(), (e.width + 7) / 8, (e.height + 7) / 8, 1);
        });
    return out;
}

VignettePass::Outputs VignettePass::addTo(RenderGraph& graph, Blackboard& bb,
                                          const VignetteSettings& settings) const {
    const Outputs out = addTo(graph, {.color = bb.get(kColor, "vignette")}, settings);
    bb.put(kColor, out.color, "vignette");
    return out;
}

} // namespace glint::passes
