#pragma once
// Half-resolution SSR (issue #12 item 5): the trace runs one ray per 2x2 quad into
// half-size images; this pass brings them to full resolution with a depth- and
// normal-aware blend of the four nearest quads (shaders/include/ssr_upsample_main.glsl).
#include "gpu/pipeline.h"
#include "graph/render_graph.h"
#include "ssr/ssr_camera.h"

#include <memory>

namespace glint::passes {

class SsrUpsampler {
public:
    struct Inputs {
        graph::TextureHandle depth, normalMask; // full resolution, standard depth convention
        graph::TextureHandle halfReflection;    // the trace's output
        graph::TextureHandle halfHits;          // instrumented runs only (else invalid)
        graph::TextureHandle reflection;        // the full-resolution images the pass writes
        graph::TextureHandle hits;              // instrumented runs only
        float maxRoughness = 1.0f;
        SsrCameraUniforms camera;
    };
    struct Outputs {
        graph::TextureHandle reflection; // the written versions of Inputs::reflection / hits
        graph::TextureHandle hits;
    };

    explicit SsrUpsampler(gpu::Context& context) : context_(context) {}
    Outputs addTo(graph::RenderGraph& graph, const Inputs& in) const;

private:
    const gpu::ComputePipeline& pipeline(bool instrumented) const;
    gpu::Context& context_;
    // Made on first use; addTo stays const for its callers (one thread builds a graph at a time).
    mutable std::unique_ptr<gpu::ComputePipeline> pipelines_[2];
};

} // namespace glint::passes
