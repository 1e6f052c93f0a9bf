#include "ssr/ssr_upsample.h"

#include "gpu/context.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

const gpu::ComputePipeline& SsrUpsampler::pipeline(bool instrumented) const {
    auto& slot = pipelines_[instrumented ? 1 : 0];
    if (!slot)
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, instrumented ? "ssr_upsample_instrumented.comp" : "ssr_upsample.comp");
    return *slot;
}

SsrUpsampler::Outputs SsrUpsampler::addTo(RenderGraph& graph, const Inputs& in) const {
    const bool instrumented = in.hits.valid();
    const gpu::ComputePipeline& upsample = pipeline(instrumented);
    Outputs out{.reflection = in.reflection, .hits = in.hits};
    graph.addPass(
        "ssr-upsample", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.depth);
            b.sample(in.normalMask);
            b.sample(in.halfReflection);
            out.reflection = b.writeStorage(out.reflection);
            if (instrumented) {
                b.sample(in.halfHits);
                out.hits = b.writeStorage(out.hits);
            }
        },
        [&upsample, in, out, instrumented](PassContext& ctx) {
            PassBindings bindings = ctx.bindPipeline(upsample);
            bindings.bind("FrameUniforms", ctx.uploadUniform(in.camera))
                .bind("depthTexture", in.depth)
                .bind("normalMaskTexture", in.normalMask)
                .bind("halfReflection", in.halfReflection)
                .bind("reflectionImage", out.reflection);
            if (instrumented)
                bindings.bind("halfHits", in.halfHits).bind("hitImage", out.hits);
            bindings.pushConstants(in.maxRoughness).commit();
            const Extent e = ctx.extent(out.reflection);
            vkCmdDispatch(ctx.cmd(), (e.width + 7) / 8, (e.height + 7) / 8, 1);
        });
    return out;
}

} // namespace glint::passes
