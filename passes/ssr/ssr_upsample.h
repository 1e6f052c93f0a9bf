#pragma once
// Half-resolution SSR (issue #12 item 5): the trace runs one ray per 2x2 quad into
// half-size images; this pass brings them to full resolution with a depth- and
// normal-aware blend of the four nearest quads (shaders/include/ssr_upsample_main.glsl).
#include "gpu/pipeline.h"
#include "graph/render_graph.h"
#include "ssr/ssr_camera.h"

#include <memory>

namespace glint::passes {

struct SsrUpsample {
    graph::TextureHandle depth, normalMask; // full resolution, standard depth convention
    graph::TextureHandle halfReflection;    // the trace's output
    graph::TextureHandle halfHits;          // instrumented runs only (else invalid)
    graph::TextureHandle reflection;        // full-resolution outputs; replaced by the written versions
    graph::TextureHandle hits;              // instrumented runs only
    float maxRoughness = 1.0f;
    SsrCameraUniforms camera;
};

class SsrUpsampler {
public:
    explicit SsrUpsampler(gpu::Context& context) : context_(context) {}
    void addTo(graph::RenderGraph& graph, SsrUpsample& in);

private:
    const gpu::ComputePipeline& pipeline(bool instrumented);
    gpu::Context& context_;
    std::unique_ptr<gpu::ComputePipeline> pipelines_[2];
};

} // namespace glint::passes
