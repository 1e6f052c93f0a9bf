#pragma once
// Ground truth for SSR on a planar floor. The true mirror reflection of a plane is the
// scene seen from the camera mirrored in that plane, with the plane itself removed. For
// every floor pixel it tells where the reflected ray really lands (the true point), and
// whether a screen-space tracer can find it: visible in the main view (depth and normal
// agree there), sky, off-screen or occluded. Metrics compare a tracer's hit buffer and
// reflection image against it.
#include "gpu/context.h"
#include "gpu/readback.h"
#include "io/png.h"
#include "render_helpers.h"
#include "scene/scene.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace glint::testing {

enum class TruthKind : uint8_t {
    NotFloor,  // not a pixel of the mirror plane
    Visible,   // the true point is on screen and visible in the main view
    Sky,       // the reflected ray leaves the scene
    OffScreen, // the true point projects outside the screen (or behind the camera)
    Occluded,  // on screen, but something else is in front of it in the main view
};

struct TruthPixel {
    TruthKind kind = TruthKind::NotFloor;
    glm::vec2 truePixel{0.0f};         // main-view pixel coordinates of the true point (Visible)
    glm::vec3 mirrorColor{0.0f};       // linear HDR colour of the true mirror image
    glm::vec3 sceneColorAtTruth{0.0f}; // main-view colour at the true point (Visible): the best SSR can copy
};

struct MirrorTruth {
    uint32_t width = 0, height = 0;
    std::vector<TruthPixel> pixels;
    const TruthPixel& at(uint32_t x, uint32_t y) const { return pixels[std::size_t(y) * width + x]; }
};

// The floor: the plane y = 0 with normal +y, drawn by the meshes of material "floor".
scene::Scene withoutFloor(const scene::Scene& scene);
scene::Camera mirroredInFloor(const scene::Camera& camera);

// `main` is a capture (depth, normal+mask, scene color) of the main view; the mirror
// view is rendered here with the same pipeline and size.
MirrorTruth buildMirrorTruth(gpu::Context& context, const scene::Scene& scene, const RenderResult& main,
                             const RenderOptions& options);

struct QualityMetrics {
    std::size_t floor = 0;
    std::size_t visible = 0, hitsWithin = 0, hitsWrong = 0, visibleMissed = 0;
    std::size_t skyOrOffScreen = 0, falseHits = 0;
    std::size_t occluded = 0, occludedHits = 0;
    // Reflection colour against the true mirror image, tonemapped 8-bit units, over
    // floor pixels whose truth is visible: the tracer's result and, for comparison,
    // the best a screen-space method can do (the main view's colour at the true point).
    double meanColorError = 0.0, colorWithin8 = 0.0, bestMeanColorError = 0.0, bestColorWithin8 = 0.0;

    double hitShare() const { return visible ? double(hitsWithin) / double(visible) : 0.0; }
    double falseHitShare() const { return skyOrOffScreen ? double(falseHits) / double(skyOrOffScreen) : 0.0; }
};

// `hits` is SsrPass::Outputs::hits (uv, status); `reflection` the reflection-only image, may
// be empty (then the colour figures stay 0).
QualityMetrics measureQuality(const MirrorTruth& truth, const gpu::HostImage& hits,
                              const gpu::HostImage& reflection, float withinPixels = 1.5f);

// Floor pixels colour-coded: correct hit green, wrong hit (visible truth, hit farther
// than `withinPixels`) orange, false hit (sky/off-screen truth) red, missed visible
// truth blue, correct miss grey, occluded truth dark purple (hit) / black (miss); the
// rest of the picture dimmed from `shown`.
io::Rgba8Image qualityErrorImage(const MirrorTruth& truth, const gpu::HostImage& hits,
                                 const io::Rgba8Image& shown, float withinPixels = 1.5f);

// Thresholds every shipped tracer meets at its default settings on the built-in scene
// (320x180, tests/image/ssr_quality_test.cpp).
constexpr double kMinHitShare = 0.95;
constexpr double kMaxFalseHitShare = 0.0075;

// Thresholds every shipped tracer meets at the default settings (tests/image at
// 320x180); returns what fails, empty when none.
std::vector<std::string> qualityFailures(const QualityMetrics& m);

// Tonemapped (exposure 1, ACES fit as composite.frag) and sRGB-encoded, 0..255.
glm::vec3 displayValue(glm::vec3 linearHdr);

} // namespace glint::testing
