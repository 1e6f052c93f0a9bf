#include "ssr_temporal/ssr_temporal_pass.h"

#include "core/error.h"
#include "gpu/context.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

namespace {

// Mirrors the uniform block of shaders/ssr_temporal.comp (std140).
struct TemporalUniforms {
    glm::mat4 viewProjection;
    glm::mat4 inverseViewProjection;
    glm::mat4 previousViewProjection;
    glm::vec4 viewport;
    glm::vec4 parameters; // mirrorRoughness, maxHistory, clampSigma, reset
    glm::vec4 maxRoughness;
};

void dispatch8x8(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}

} // namespace

SsrTemporalPass::SsrTemporalPass(gpu::Context& context)
    : temporal_(context, "ssr_temporal.comp",
                {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                 {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                 {7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                 {8, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                 {9, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                0),
      view_(context, "ssr_history_view.comp",
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
            sizeof(float)) {}

SsrTemporalOutputs SsrTemporalPass::addTo(RenderGraph& graph, const SsrTemporalInputs& in,
                                          const SsrTemporalSettings& settings) const {
    if (!in.raw.valid() || !in.depth.valid() || !in.normalMask.valid())
        throw Error("SSR temporal pass: needs the raw reflection, depth and normal/mask textures");
    if (settings.maxHistory < 1 || settings.maxHistory > 255)
        throw Error("SSR temporal pass: maxHistory must be within [1, 255] frames");
    const Extent e = graph.desc().outputExtent;
    // The history is the pass's own across frames: names identify it to the executor.
    HistoryTexture color = graph.createHistoryTexture("ssr-history-color", {VK_FORMAT_R16G16B16A16_SFLOAT});
    HistoryTexture info = graph.createHistoryTexture("ssr-history-info", {VK_FORMAT_R32G32B32A32_SFLOAT});
    HistoryTexture normal = graph.createHistoryTexture("ssr-history-normal", {VK_FORMAT_R16G16B16A16_SFLOAT});
    TemporalUniforms u;
    u.viewProjection = in.viewProjection;
    u.inverseViewProjection = glm::inverse(in.viewProjection);
    u.previousViewProjection = in.previousViewProjection;
    u.viewport = {float(e.width), float(e.height), 1.0f / float(e.width), 1.0f / float(e.height)};
    u.parameters = {settings.mirrorRoughness, float(settings.maxHistory), settings.clampSigma,
                    in.resetHistory ? 1.0f : 0.0f};
    u.maxRoughness = {settings.maxRoughness, 0.0f, 0.0f, 0.0f};
    SsrTemporalOutputs out;
    graph.addPass(
        "ssr-temporal", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.raw);
            b.sample(in.depth);
            b.sample(in.normalMask);
            b.sample(color.previous);
            b.sample(info.previous);
            b.sample(normal.previous);
            color.current = b.writeStorage(color.current);
            info.current = b.writeStorage(info.current);
            normal.current = b.writeStorage(normal.current);
        },
        [this, in, color, info, normal, u](PassContext& ctx) {
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            const UploadedRange data = ctx.uploadUniform(u);
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, temporal_.handle());
            gpu::DescriptorWriter()
                .uniformBuffer(0, data.buffer, data.offset, data.size)
                .sampledImage(1, ctx.view(in.raw), nearest, ro)
                .sampledImage(2, ctx.view(in.depth), nearest, ro)
                .sampledImage(3, ctx.view(in.normalMask), nearest, ro)
                .sampledImage(4, ctx.view(color.previous), nearest, ro)
                .sampledImage(5, ctx.view(info.previous), nearest, ro)
                .sampledImage(6, ctx.view(normal.previous), nearest, ro)
                .storageImage(7, ctx.view(color.current))
                .storageImage(8, ctx.view(info.current))
                .storageImage(9, ctx.view(normal.current))
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, temporal_.layout());
            dispatch8x8(ctx.cmd(), ctx.extent(color.current));
        });
    out.accumulated = color.current;
    out.info = info.current;
    return out;
}

TextureHandle SsrTemporalPass::addConfidenceView(RenderGraph& graph, TextureHandle info,
                                                 uint32_t maxHistory) const {
    TextureHandle shown = graph.createTexture("ssr-view-confidence", {VK_FORMAT_R16G16B16A16_SFLOAT});
    const float frames = float(maxHistory);
    graph.addPass(
        "ssr-confidence-view", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(info);
            shown = b.writeStorage(shown);
        },
        [this, info, shown, frames](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, view_.handle());
            gpu::DescriptorWriter()
                .sampledImage(0, ctx.view(info), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                              VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                .storageImage(1, ctx.view(shown))
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, view_.layout());
            vkCmdPushConstants(ctx.cmd(), view_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(frames),
                               &frames);
            dispatch8x8(ctx.cmd(), ctx.extent(shown));
        });
    return shown;
}

} // namespace glint::passes
