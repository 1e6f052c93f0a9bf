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

SsrDenoisePass::SsrDenoisePass(gpu::Context& context)
    : pipeline_(context, "ssr_denoise.comp",
                {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                sizeof(DenoiseParams)) {}

TextureHandle SsrDenoisePass::addTo(RenderGraph& graph, const SsrDenoiseInputs& in,
                                    const SsrDenoiseSettings& settings, const std::string& name) const {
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
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            gpu::DescriptorWriter()
                .sampledImage(1, ctx.view(in.raw), nearest, ro)
                .sampledImage(2, ctx.view(in.accumulated), nearest, ro)
                .sampledImage(3, ctx.view(in.info), nearest, ro)
                .sampledImage(4, ctx.view(in.normalMask), nearest, ro)
                .storageImage(5, ctx.view(out))
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout());
            vkCmdPushConstants(ctx.cmd(), pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params),
                               &params);
            const Extent e = ctx.extent(out);
            vkCmdDispatch(ctx.cmd(), (e.width + 7) / 8, (e.height + 7) / 8, 1);
        });
    return out;
}

} // namespace glint::passes
