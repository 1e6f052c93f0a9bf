#pragma once
// Everything an engineer tunes SSR with. The defaults are a shipping renderer's:
// view-space thickness, self-hit and back-face guards, rays toward the camera traced,
// fades on and a Fresnel-weighted composite over the environment. SsrSettings::article()
// gives Sugu Lee's tracer as published ("Screen Space Reflection", 2021).
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace glint::passes {

enum class SsrTracer {
    LinearV0, // one depth sample per iteration, branch on hit
    LinearV1, // batches of four samples
    LinearV2, // batches of four, hits picked by conditional assignment
    HiZ,      // min-depth pyramid traversal (needs the Hi-Z pass)
};

enum class SsrView {
    Final,      // the scene with reflections composited
    Reflection, // the reflection colour only (environment where the ray missed)
    HitMask,    // hit / miss / not traced in three colours
    Steps,      // heat map of depth samples per pixel, with the ramp as legend
    // Glossy chain (SsrSettings::glossy on; rendered by SsrChain): the reflection colour of
    // this frame's stochastic rays, after temporal accumulation, the history length as a
    // grey ramp (red: history rejected, white: the longest history), after the denoise.
    Raw,
    Accumulated,
    Confidence,
    Denoised,
};

// Glossy reflections: GGX-sampled rays, temporal accumulation, spatial denoise.
struct SsrGlossy {
    bool enabled = false;          // off: every traced pixel reflects the exact mirror ray
    float mirrorRoughness = 0.02f; // at or below: the exact mirror ray, passed through unfiltered
    uint32_t maxHistory = 32;      // frames of history the roughest pixels average (1..255)
    float clampSigma = 1.5f;       // neighbourhood clamp box, standard deviations (at roughness 0.5)
    float denoiseRadius = 6.0f;    // pixels, for the roughest pixels with a fresh history; 0: no denoise
    // History is reset when the camera moves farther than this (world units) or turns more
    // than jumpAngle (degrees) in one frame: a cut, not motion to reproject.
    float jumpDistance = 2.0f;
    float jumpAngle = 30.0f;
    // Reproject the history also by the reflected hit's motion (SsrTemporalSettings::
    // hitReprojection). Needs the hit buffer: the trace writes it (its hit-buffer variant,
    // without the instrumented one's statistics).
    bool hitReprojection = false;
};

// How far behind a surface the ray may be and still hit it.
enum class SsrThickness {
    ClipSpace, // the article's window in clip-space depth (MAX_THICKNESS = 0.001)
    ViewSpace, // maxThickness view-space units up to 1 unit away, growing linearly with distance beyond
};

enum class SsrComposite {
    Fresnel,    // replace the environment specular by the reflection, weighted by confidence and the BRDF
    ArticleAdd, // the article's colour + reflection at full strength (for comparison)
};

struct SsrSettings {
    SsrTracer tracer = SsrTracer::LinearV2;
    int maxIterations = 2000; // the article's MAX_ITERATION
    SsrThickness thicknessMode = SsrThickness::ViewSpace;
    float maxThickness = 0.03f; // in the units of thicknessMode (the article: 0.001 clip-space)
    // Pixels; hits nearer the ray's start are self-hits and rejected. 1 keeps the linear
    // tracer's first sample (one pixel out) and rejects Hi-Z hits inside the start pixel;
    // 2 lost the floor's contact lines (measured in docs/QUALITY.md).
    float minAdvance = 1.0f;
    bool rejectBackFaces = true;   // a hit whose normal faces the way the ray goes is behind an object
    bool traceTowardCamera = true; // off: such rays are not traced (the article)
    bool refineHits = true;        // linear tracers: bisect the last step for the crossing (the article: off)
    // Linear tracers: also test where the ray leaves each sample's texel against that
    // texel's depth, so a surface one pixel tall along the ray is not stepped over
    // (issue #10; the article: off). No extra depth fetch.
    bool crossingTest = true;
    // Both tracers: where the ray passes from in front of a texel to far behind the next one
    // (or onto the background), test it against that texel's surface plane (its centre
    // depth and the normal target's normal) instead of the centre depth alone, so a
    // surface the view sees edge-on as one pixel row is hit where the ray crosses it
    // (issue #10; the article: off). Per such candidate, never per step: one normal fetch
    // (linear) or the texel's depth and normal (Hi-Z).
    bool depthPlaneTest = true;
    float maxRoughness = 0.6f; // rougher surfaces are not traced (their environment term stays)
    // Fades of the confidence (0: off).
    float edgeFade = 0.05f;        // fraction of the screen at its border
    float maxDistance = 30.0f;     // view-space units from the ray's start where hits have faded out...
    float distanceFade = 0.25f;    // ...over this fraction of maxDistance
    float towardCameraFade = 0.6f; // view-space z of the reflection direction where hits have faded out
    SsrComposite composite = SsrComposite::Fresnel;
    SsrView view = SsrView::Final;
    SsrGlossy glossy;
    // Also write the hit buffer (hit position, status, samples) and step statistics;
    // implied by the HitMask and Steps views. Same tracer code, one extra specialization.
    bool instrument = false;
    // Whether the pass runs its instrumented variant (asked for, or needed by the view).
    bool instrumented() const { return instrument || view == SsrView::HitMask || view == SsrView::Steps; }
    // Whether the trace writes the hit buffer: instrumented, or for the glossy chain's hit reprojection.
    bool writesHits() const { return instrumented() || (glossy.enabled && glossy.hitReprojection); }
    // Whether the view is one of the glossy chain's (needs SsrChain and glossy.enabled).
    bool glossyView() const { return view >= SsrView::Raw; }

    // Hi-Z tracer only.
    int hizStartLevel = 2;
    int hizStopLevel = 0;
    // Threads per workgroup of the tracing pass. 8x16 was the fastest of six shapes for
    // every tracer on an H100 at 3840x2160 (docs/PERFORMANCE.md).
    uint32_t workgroupWidth = 8;
    uint32_t workgroupHeight = 16;

    // Performance (issue #12). Tile classification: a pass lists the workgroup-sized tiles
    // that hold a pixel to trace and the trace dispatches indirectly over that list; the
    // classification pass writes the output of every other tile (the image is the same).
    bool classifyTiles = true;
    // Wave-level early exit (FidelityFX SSSR's minimum traversal occupancy): when fewer
    // than this many lanes of a subgroup are still tracing, the rest stop and miss (they
    // get the environment). 0: off. In lanes, so it depends on the subgroup size (32 on
    // NVIDIA, 8 on lavapipe).
    uint32_t minTraceOccupancy = 0;
    // Samples per batch of the batched linear tracers (v1, v2): 4 (the article) or 2
    // (fewer live registers). Same samples, same hits.
    uint32_t linearBatch = 4;
    // Half-resolution tracing: one ray per 2x2 pixels (the top-left one's depth and normal),
    // then a depth- and normal-aware upsample to full resolution (ssr_upsample.comp).
    bool halfResolution = false;

    // The article's tracer and composite: clip-space thickness 0.001, no guards, rays
    // toward the camera not traced, no fades, colour + reflection.
    static SsrSettings article();
};

const char* tracerName(SsrTracer tracer);
const char* viewName(SsrView view);
// Parse "linear-v0" | "linear-v1" | "linear-v2" | "hiz"; nullopt if unknown.
std::optional<SsrTracer> parseTracer(const std::string& name);
std::optional<SsrView> parseView(const std::string& name);

// Throws glint::Error naming the field for a setting out of its range (SsrPass::addTo and the
// command lines check with it before any work).
void validateSettings(const SsrSettings& settings);

} // namespace glint::passes
