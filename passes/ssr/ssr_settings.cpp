#include "ssr/ssr_settings.h"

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

} // namespace glint::passes
