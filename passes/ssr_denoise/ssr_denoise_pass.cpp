#include "ssr_denoise/ssr_denoise_pass.h"

#include "core/error.h"
#include "gpu/context.h"
#include "graph/pass_context.h"

#include <cmath>

namespace glint::passes {

using namespace graph;

namespace {
struct DenoiseParams { // mirrors the push constants of shaders/ssr_denoise.comp
    float maxRadius;
    float mirrorRoughness;
    float maxRoughness;
};
} // namespace

SsrDenoisePass::SsrDenoisePass(gpu::Context& context) : pipeline_(context, "ssr_denoise.comp") {}

SsrDenoisePass::Outputs SsrDenoisePass::addTo(RenderGraph& graph, const Inputs& in,
                                              const SsrDenoiseSettings& settings,
                                              const std::string& name) const {
    if (!in.raw.valid() || !in.accumulated.valid() || !in.info.valid() || !in.normalMask.valid())
        throw Error(name + ": needs the raw and accumulated reflection, the history info and normal/mask");
    if (!(settings.maxRadius >= 0.0f && settings.maxRadius <= 32.0f))
        throw Error(name + ": maxRadius must be within [0, 32] pixels");
    TextureHandle out = graph.createTexture(name, {VK_FORMAT_R16G16B16A16_SFLOAT});
    const DenoiseParams params{settings.maxRadius, settings.mirrorRoughness, settings.maxRoughness};
    graph.addPass(
        name, PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.raw);
            b.sample(in.accumulated);
            b.sample(in.info);
            b.sample(in.normalMask);
            out = b.writeStorage(out);
        },
        [this, in, out, params](PassContext& ctx) {
            ctx.bindPipeline(pipeline_)
                .bind("rawTexture", in.raw)
                .bind("accumulatedTexture", in.accumulated)
                .bind("infoTexture", in.info)
                .bind("normalMaskTexture", in.normalMask)
                .bind("outputImage", out)
                .pushConstants(params)
                .commit();
            const Extent e = ctx.extent(out);
            vkCmdDispatch(ctx.cmd(), (e.width + 7) / 8, (e.height + 7) / 8, 1);
        });
    return {.color = out};
}

} // namespace glint::passes
