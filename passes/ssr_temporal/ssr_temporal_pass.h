#pragma once
// Temporal accumulation of SSR's glossy reflections (shaders/ssr_temporal.comp): this
// frame's stochastic reflection averaged with the reprojected history, kept in the
// graph's history textures. Also the history-confidence view. Needs no other pass's
// types: the camera comes as matrices in the standard depth convention.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

#include <glm/glm.hpp>
#include <memory>

namespace glint::passes {

struct SsrTemporalSettings {
    float mirrorRoughness = 0.02f; // at or below: passed through
    float maxRoughness = 0.6f;     // above: not traced, passed through
    uint32_t maxHistory = 32;      // frames the roughest pixels average
    float clampSigma = 1.5f;       // neighbourhood clamp box in standard deviations
    // Also reproject by the reflected hit's motion (Inputs::hits and cameraPosition needed).
    bool hitReprojection = false;
};

class SsrTemporalPass {
public:
    struct Inputs {
        graph::TextureHandle raw;        // RGBA16F: this frame's reflection colour, confidence
        graph::TextureHandle depth;      // standard convention (near 0, far 1), sampled
        graph::TextureHandle normalMask; // world normal xyz, smoothness w
        glm::mat4 viewProjection{1.0f};  // this frame's, standard depth
        glm::mat4 previousViewProjection{1.0f};
        bool resetHistory = false; // first frame or a camera cut: ignore the history
        // Hit reprojection only: the trace's hit buffer (RGBA32F: hit uv,
        // status) and this frame's camera position (world space).
        graph::TextureHandle hits;
        glm::vec3 cameraPosition{0.0f};
    };
    struct Outputs {
        graph::TextureHandle accumulated; // RGBA16F, premultiplied: rgb * confidence, confidence
        graph::TextureHandle info;        // RGBA32F: frames accumulated, luminance moments, view distance
    };

    explicit SsrTemporalPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const SsrTemporalSettings& settings) const;
    // The history-confidence view of `info` (RGBA16F).
    graph::TextureHandle addConfidenceView(graph::RenderGraph& graph, graph::TextureHandle info,
                                           uint32_t maxHistory) const;

private:
    gpu::ComputePipeline temporal_;
    gpu::ComputePipeline temporalHit_; // hit reprojection (constant 0 on)
    gpu::ComputePipeline view_;
};

} // namespace glint::passes
