#include "common/ssr_chain.h"

namespace glint::passes {

SsrChain::SsrChain(gpu::Context& context) : ssr_(context), temporal_(context), denoise_(context) {}

SsrChain::Outputs SsrChain::addTo(graph::RenderGraph& graph, const Inputs& inputs,
                                  const SsrSettings& settings) const {
    Outputs out;
    if (!settings.glossy.enabled) {
        out.ssr = ssr_.addTo(graph, inputs, settings);
        return out;
    }
    const SsrGlossy& g = settings.glossy;
    // With hitReprojection the trace writes the hit buffer (SsrSettings::writesHits).
    const SsrPass::Trace traced = ssr_.trace(graph, inputs, settings);
    const SsrCamera& camera = inputs.camera;
    const SsrTemporalPass::Inputs temporal{
        .raw = traced.reflection,
        .depth = traced.depth,
        .normalMask = inputs.normalMask,
        .viewProjection = traced.camera.viewProjection,
        .previousViewProjection =
            standardDepthProjection(camera.previousProjection, camera.depth) * camera.previousView,
        .resetHistory = !camera.hasPrevious ||
                        cameraJumped(camera.previousView, camera.view, g.jumpDistance, g.jumpAngle),
        .hits = traced.hits,
        .cameraPosition = glm::vec3(glm::inverse(camera.view)[3])};
    const SsrTemporalPass::Outputs accumulated = temporal_.addTo(graph, temporal,
                                                                 {.mirrorRoughness = g.mirrorRoughness,
                                                                  .maxRoughness = settings.maxRoughness,
                                                                  .maxHistory = g.maxHistory,
                                                                  .clampSigma = g.clampSigma,
                                                                  .hitReprojection = g.hitReprojection});
    const SsrDenoisePass::Inputs denoiseInputs{.raw = traced.reflection,
                                               .accumulated = accumulated.accumulated,
                                               .info = accumulated.info,
                                               .normalMask = inputs.normalMask};
    const graph::TextureHandle denoised = denoise_
                                              .addTo(graph, denoiseInputs,
                                                     {.maxRadius = g.denoiseRadius,
                                                      .mirrorRoughness = g.mirrorRoughness,
                                                      .maxRoughness = settings.maxRoughness})
                                              .color;
    const graph::TextureHandle color = ssr_.composite(graph, inputs, traced, denoised, settings);
    out.raw = traced.reflection;
    out.accumulated = accumulated.accumulated;
    out.historyInfo = accumulated.info;
    out.historyReset = temporal.resetHistory;
    if (!settings.glossyView()) {
        out.ssr = ssr_.present(graph, inputs, traced, denoised, color, settings);
        return out;
    }
    out.ssr = {.color = color, .reflection = denoised, .hits = traced.hits};
    switch (settings.view) {
    case SsrView::Raw:
        out.ssr.color = traced.reflection;
        break;
    case SsrView::Accumulated: // the temporal average alone: the denoise with radius 0
        out.ssr.color = denoise_
                            .addTo(graph, denoiseInputs,
                                   {.maxRadius = 0.0f,
                                    .mirrorRoughness = g.mirrorRoughness,
                                    .maxRoughness = settings.maxRoughness},
                                   "ssr-view-accumulated")
                            .color;
        break;
    case SsrView::Confidence:
        out.ssr.color = temporal_.addConfidenceView(graph, accumulated.info, g.maxHistory);
        break;
    default: // Denoised
        out.ssr.color = denoised;
        break;
    }
    return out;
}

SsrChain::Outputs SsrChain::addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard,
                                  const SsrSettings& settings) const {
    const Outputs out = addTo(graph, SsrPass::inputsFrom(blackboard, settings), settings);
    SsrPass::publish(blackboard, out.ssr);
    return out;
}

} // namespace glint::passes
