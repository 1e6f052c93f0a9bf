#pragma once
// glint's SSR reflection term against the ray-traced reference (tools/reference):
// per pixel that SSR handles, the radiance its composite puts in place of the
// environment's specular term, confidence x reflection + (1 - confidence) x
// pre-filtered environment, next to the reference's true term. Pixels are kept apart
// by what a screen-space tracer can know (the reference's mirror ray: its true hit
// visible in the main view, or sky) and what it cannot (off-screen, occluded), so
// tracer errors are not mixed with the limits of screen space.
#include "io/flip.h"
#include "io/png.h"
#include "reflection_reference.h"
#include "render_helpers.h"
#include "ssr/ssr_settings.h"

#include <optional>
#include <string>
#include <vector>

namespace glint::testing {

// One reflection configuration of the comparison: the reference's model and the
// roughness given to every reflective material (nullopt: the scene's own). A glossy SSR
// row is this with ReflectionModel::Ggx and SSR settings that trace GGX rays
// (ssr.glossy.enabled): the glossy chain after `frames` frames of the static camera,
// accumulated and denoised (renderGlossyCapture, glossy_renderer.h).
struct ReflectionCase {
    std::string name;
    reference::ReflectionModel model = reference::ReflectionModel::Mirror;
    std::optional<float> roughness;
    uint32_t samples = 1;
    passes::SsrSettings ssr{}; // the tracer is set per row
    uint32_t frames = 1;       // glossy SSR only
};

struct GroupFigures {
    std::size_t pixels = 0, hits = 0;
    double meanError = 0.0; // largest per-channel difference, display-encoded 8-bit units
    double flipMean = 0.0;
    // A perfect screen-space tracer on visible truth: the main view's colour at the
    // pixel of the true point. What remains is view-dependent shading no screen-space
    // method recovers; the gap to meanError/flipMean is the tracer's.
    double bestMeanError = 0.0, bestFlipMean = 0.0;
};

// Visible splits into what the tracer hit and what it missed (its own failures).
enum class ComparisonGroup : uint8_t {
    Visible,
    VisibleHit,
    VisibleMissed,
    Sky,
    OffScreen,
    Occluded,
    CanKnow,
    CannotKnow,
    Count
};
const char* groupName(ComparisonGroup g);

struct ReferenceComparison {
    GroupFigures groups[std::size_t(ComparisonGroup::Count)];
    std::size_t mismatched = 0; // camera ray hits a different surface than the raster view (silhouettes)
    io::FlipMap flip;           // per compared pixel; -1 for pixels not compared
    io::FloatImage ssrTerm;     // linear, per pixel (the reference's term where SSR does nothing)
    const GroupFigures& operator[](ComparisonGroup g) const { return groups[std::size_t(g)]; }
};

// A capture of the main view at this size, SSR as given (nullopt: off).
RenderOptions referenceCaptureOptions(uint32_t width, uint32_t height,
                                      std::optional<passes::SsrSettings> ssr);
// The reference for the scene's camera at this size.
// `environment`: the CPU bake of the HDR map the capture used (RenderOptions::environment).
reference::ReferenceFrame traceReference(const scene::Scene& scene, uint32_t width, uint32_t height,
                                         reference::ReflectionModel model, uint32_t samples = 1,
                                         const reference::EnvironmentLighting* environment = nullptr);

// glint's capture for one row of `c` with this tracer: renderScene's single frame, or
// for glossy SSR the chain after c.frames frames (renderGlossyCapture).
RenderResult renderCase(gpu::Context& context, const scene::Scene& scene, uint32_t width, uint32_t height,
                        const ReflectionCase& c, passes::SsrTracer tracer);

// `ssr` is a capture (RenderOptions::capture) with SSR on, of the same scene, camera and
// size as `frame`.
ReferenceComparison compareWithReference(const RenderResult& ssr, const reference::ReferenceFrame& frame,
                                         const reference::EnvironmentLighting* environment = nullptr);

// FLIP heat map (black -> red -> yellow -> white) of the compared pixels next to the
// truth classes (reference_output.h's colours); other pixels grey.
io::Rgba8Image comparisonHeatMap(const ReferenceComparison& c, const reference::ReferenceFrame& frame);

} // namespace glint::testing
