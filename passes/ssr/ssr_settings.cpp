#include "ssr/ssr_settings.h"

#include "core/error.h"

#include <cmath>
#include <string>

namespace glint::passes {

SsrSettings SsrSettings::article() {
    SsrSettings s;
    s.thicknessMode = SsrThickness::ClipSpace;
    s.maxThickness = 0.001f;
    s.minAdvance = 0.0f;
    s.rejectBackFaces = false;
    s.traceTowardCamera = false;
    s.refineHits = false;
    s.crossingTest = false;
    s.depthPlaneTest = false;
    s.maxRoughness = 1.0f;
    s.edgeFade = 0.0f;
    s.distanceFade = 0.0f;
    s.towardCameraFade = 0.0f;
    s.composite = SsrComposite::ArticleAdd;
    return s;
}

const char* tracerName(SsrTracer tracer) {
    switch (tracer) {
    case SsrTracer::LinearV0:
        return "linear-v0";
    case SsrTracer::LinearV1:
        return "linear-v1";
    case SsrTracer::LinearV2:
        return "linear-v2";
    case SsrTracer::HiZ:
        return "hiz";
    }
    return "?";
}

const char* viewName(SsrView view) {
    switch (view) {
    case SsrView::Final:
        return "final";
    case SsrView::Reflection:
        return "reflection";
    case SsrView::HitMask:
        return "hitmask";
    case SsrView::Steps:
        return "steps";
    case SsrView::Raw:
        return "raw";
    case SsrView::Accumulated:
        return "accumulated";
    case SsrView::Confidence:
        return "confidence";
    case SsrView::Denoised:
        return "denoised";
    }
    return "?";
}

std::optional<SsrTracer> parseTracer(const std::string& name) {
    for (SsrTracer t : {SsrTracer::LinearV0, SsrTracer::LinearV1, SsrTracer::LinearV2, SsrTracer::HiZ})
        if (name == tracerName(t))
            return t;
    return std::nullopt;
}

std::optional<SsrView> parseView(const std::string& name) {
    for (SsrView v : {SsrView::Final, SsrView::Reflection, SsrView::HitMask, SsrView::Steps, SsrView::Raw,
                      SsrView::Accumulated, SsrView::Confidence, SsrView::Denoised})
        if (name == viewName(v))
            return v;
    return std::nullopt;
}

void validateSettings(const SsrSettings& s) {
    if (s.hizStopLevel < 0 || s.hizStartLevel < s.hizStopLevel)
        throw Error("SSR pass: Hi-Z levels need 0 <= hizStopLevel <= hizStartLevel");
    if (s.maxIterations < 1)
        throw Error("SSR pass: maxIterations must be at least 1 (got " + std::to_string(s.maxIterations) +
                    ")");
    if (!(s.maxThickness > 0.0f) || !std::isfinite(s.maxThickness))
        throw Error("SSR pass: maxThickness must be a positive number");
    if (!(s.edgeFade >= 0.0f && s.edgeFade <= 0.5f)) // also rejects NaN
        throw Error("SSR pass: edgeFade must be within [0, 0.5]");
    if (!(s.minAdvance >= 0.0f) || s.minAdvance > 64.0f)
        throw Error("SSR pass: minAdvance must be within [0, 64] pixels");
    if (!(s.maxRoughness >= 0.0f && s.maxRoughness <= 1.0f))
        throw Error("SSR pass: maxRoughness must be within [0, 1]");
    if (!(s.distanceFade >= 0.0f && s.distanceFade <= 1.0f))
        throw Error("SSR pass: distanceFade must be within [0, 1]");
    if (s.distanceFade > 0.0f && !(s.maxDistance > 0.0f && std::isfinite(s.maxDistance)))
        throw Error("SSR pass: maxDistance must be a positive number when distanceFade is on");
    if (!(s.towardCameraFade >= 0.0f && s.towardCameraFade <= 1.0f))
        throw Error("SSR pass: towardCameraFade must be within [0, 1]");
    const SsrGlossy& g = s.glossy;
    if (!(g.mirrorRoughness >= 0.0f && g.mirrorRoughness <= 1.0f))
        throw Error("SSR pass: glossy.mirrorRoughness must be within [0, 1]");
    if (g.maxHistory < 1 || g.maxHistory > 255)
        throw Error("SSR pass: glossy.maxHistory must be within [1, 255] frames");
    if (!(g.clampSigma > 0.0f && g.clampSigma <= 16.0f))
        throw Error("SSR pass: glossy.clampSigma must be within (0, 16]");
    if (!(g.denoiseRadius >= 0.0f && g.denoiseRadius <= 32.0f))
        throw Error("SSR pass: glossy.denoiseRadius must be within [0, 32] pixels");
    if (!(g.jumpDistance > 0.0f) || !std::isfinite(g.jumpDistance))
        throw Error("SSR pass: glossy.jumpDistance must be a positive number");
    if (!(g.jumpAngle > 0.0f && g.jumpAngle <= 180.0f))
        throw Error("SSR pass: glossy.jumpAngle must be within (0, 180] degrees");
    if (s.glossyView() && !g.enabled)
        throw Error(std::string("SSR pass: the '") + viewName(s.view) + "' view needs glossy reflections on");
    if (s.linearBatch != 2 && s.linearBatch != 4)
        throw Error("SSR pass: linearBatch must be 2 or 4 (got " + std::to_string(s.linearBatch) + ")");
    if (s.minTraceOccupancy > 128)
        throw Error("SSR pass: minTraceOccupancy must be within [0, 128] lanes (got " +
                    std::to_string(s.minTraceOccupancy) + ")");
}

} // namespace glint::passes
