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
    glm::vec4 cameraPosition;
};

void dispatch8x8(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}

} // namespace

SsrTemporalPass::SsrTemporalPass(gpu::Context& context)
    : temporal_(context, "ssr_temporal.comp"), temporalHit_(context, "ssr_temporal.comp", {{0, 1u}}),
      view_(context, "ssr_history_view.comp") {}

SsrTemporalPass::Outputs SsrTemporalPass::addTo(RenderGraph& graph, const Inputs& in,
                                                const SsrTemporalSettings& settings) const {
    if (!in.raw.valid() || !in.depth.valid() || !in.normalMask.valid())
        throw Error("SSR temporal pass: needs the raw reflection, depth and normal/mask textures");
    if (settings.maxHistory < 1 || settings.maxHistory > 255)
        throw Error("SSR temporal pass: maxHistory must be within [1, 255] frames");
    if (settings.hitReprojection && !in.hits.valid())
        throw Error("SSR temporal pass: hit reprojection needs Inputs::hits (the trace's hit buffer)");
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
    u.cameraPosition = glm::vec4(in.cameraPosition, 1.0f);
    const bool hitReprojection = settings.hitReprojection;
    // Without hit reprojection the shader never reads the hit buffer; the raw image fills the binding.
    const TextureHandle hits = hitReprojection ? in.hits : in.raw;
    graph.addPass(
        "ssr-temporal", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.raw);
            b.sample(in.depth);
            b.sample(in.normalMask);
            b.sample(color.previous);
            b.sample(info.previous);
            b.sample(normal.previous);
            if (hitReprojection)
                b.sample(hits);
            color.current = b.writeStorage(color.current);
            info.current = b.writeStorage(info.current);
            normal.current = b.writeStorage(normal.current);
        },
        [this, in, color, info, normal, u, hits, hitReprojection](PassContext& ctx) {
            ctx.bindPipeline(hitReprojection ? temporalHit_ : temporal_)
                .bind("TemporalUniforms", ctx.uploadUniform(u))
                .bind("rawTexture", in.raw)
                .bind("depthTexture", in.depth)
                .bind("normalMaskTexture", in.normalMask)
                .bind("previousColor", color.previous)
                .bind("previousInfo", info.previous)
                .bind("previousNormal", normal.previous)
                .bind("colorOut", color.current)
                .bind("infoOut", info.current)
                .bind("normalOut", normal.current)
                .bind("hitTexture", hits)
                .commit();
            dispatch8x8(ctx.cmd(), ctx.extent(color.current));
        });
    return {.accumulated = color.current, .info = info.current};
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
            ctx.bindPipeline(view_)
                .bind("infoTexture", info)
                .bind("outputImage", shown)
                .pushConstants(frames)
                .commit();
            dispatch8x8(ctx.cmd(), ctx.extent(shown));
        });
    return shown;
}

} // namespace glint::passes
