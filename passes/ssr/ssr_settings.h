#pragma once
// Everything an engineer tunes SSR with. Defaults are the seed's published constants.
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
    Final,      // scene color + reflection
    Reflection, // reflection color only
    HitMask,    // hit / miss / not traced in three colours
    Steps,      // heat map of depth samples per pixel, with the ramp as legend
};

struct SsrSettings {
    SsrTracer tracer = SsrTracer::LinearV2;
    int maxIterations = 2000;                        // the seed's MAX_ITERATION
    float maxThickness = 0.001f;                     // the seed's MAX_THICKNESS, in clip-space depth
    glm::vec4 fallbackColor{0.0f, 0.0f, 1.0f, 1.0f}; // the seed's sky colour for misses
    float edgeFade = 0.0f; // fade hits within this fraction of the screen border; 0: off (the seed)
    SsrView view = SsrView::Final;
    // Also write the hit buffer (hit position, status, samples) and step statistics;
    // implied by the HitMask and Steps views. Same tracer code, one extra specialization.
    bool instrument = false;
    // Whether the pass runs its instrumented variant (asked for, or needed by the view).
    bool instrumented() const { return instrument || view == SsrView::HitMask || view == SsrView::Steps; }

    // Hi-Z tracer only.
    int hizStartLevel = 2;
    int hizStopLevel = 0;
    bool traceTowardCamera = false; // the author's backward-ray handling; off: such rays are not traced
    // Threads per workgroup of the tracing pass. 8x16 was the fastest of six shapes for
    // every tracer on an H100 at 3840x2160 (docs/PERFORMANCE.md).
    uint32_t workgroupWidth = 8;
    uint32_t workgroupHeight = 16;

};

const char* tracerName(SsrTracer tracer);
const char* viewName(SsrView view);
// Parse "linear-v0" | "linear-v1" | "linear-v2" | "hiz"; nullopt if unknown.
std::optional<SsrTracer> parseTracer(const std::string& name);
std::optional<SsrView> parseView(const std::string& name);

} // namespace glint::passes
