#include "common/ssr_chain.h"

namespace glint::passes {

SsrChain::SsrChain(gpu::Context& context) : ssr_(context), temporal_(context), denoise_(context) {}

SsrChainOutputs SsrChain::addTo(graph::RenderGraph& graph, const SsrInputs& inputs,
                                const SsrSettings& settings) {
    SsrChainOutputs out;
    if (!settings.glossy.enabled) {
        out.ssr = ssr_.addTo(graph, inputs, settings);
        return out;
    }
    const SsrGlossy& g = settings.glossy;
    const SsrTrace traced = ssr_.trace(graph, inputs, settings);
    const SsrCamera& camera = inputs.camera;
    SsrTemporalInputs temporal;
    temporal.raw = traced.reflection;
    temporal.depth = traced.depth;
    temporal.normalMask = inputs.normalMask;
    temporal.viewProjection = traced.camera.viewProjection;
    temporal.previousViewProjection =
        standardDepthProjection(camera.previousProjection, camera.depth) * camera.previousView;
    temporal.resetHistory =
        !camera.hasPrevious || cameraJumped(camera.previousView, camera.view, g.jumpDistance, g.jumpAngle);
    const SsrTemporalOutputs accumulated = temporal_.addTo(
        graph, temporal, {g.mirrorRoughness, settings.maxRoughness, g.maxHistory, g.clampSigma});
    const SsrDenoiseInputs denoiseInputs{traced.reflection, accumulated.accumulated, accumulated.info,
                                         inputs.normalMask};
    const graph::TextureHandle denoised =
        denoise_.addTo(graph, denoiseInputs, {g.denoiseRadius, g.mirrorRoughness, settings.maxRoughness});
    const graph::TextureHandle color = ssr_.composite(graph, inputs, traced, denoised, settings);
    out.raw = traced.reflection;
    out.accumulated = accumulated.accumulated;
    out.historyInfo = accumulated.info;
    out.historyReset = temporal.resetHistory;
    if (!settings.glossyView()) {
        out.ssr = ssr_.present(graph, inputs, traced, denoised, color, settings);
        return out;
    }
    out.ssr = {color, denoised, traced.hits};
    switch (settings.view) {
    case SsrView::Raw:
        out.ssr.color = traced.reflection;
        break;
    case SsrView::Accumulated: // the temporal average alone: the denoise with radius 0
        out.ssr.color = denoise_.addTo(graph, denoiseInputs, {0.0f, g.mirrorRoughness, settings.maxRoughness},
                                       "ssr-view-accumulated");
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

} // namespace glint::passes
