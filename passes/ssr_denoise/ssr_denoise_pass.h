#pragma once
// Spatial denoise of SSR's accumulated glossy reflections (shaders/ssr_denoise.comp): an
// edge-aware blur whose radius follows roughness and the frames accumulated; mirrors get
// the raw reflection bit for bit. Output: RGBA16F reflection colour + confidence, what the
// SSR composite reads.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

#include <string>

namespace glint::passes {

struct SsrDenoiseSettings {
    float maxRadius = 6.0f;        // pixels, roughest pixels with one frame; 0: only un-premultiply
    float mirrorRoughness = 0.02f; // at or below: passed through
    float maxRoughness = 0.6f;     // above: not traced, passed through
};

class SsrDenoisePass {
public:
    struct Inputs {
        graph::TextureHandle raw; // this frame's reflection (mirrors and untraced pixels pass through)
        graph::TextureHandle accumulated; // premultiplied, from SsrTemporalPass
        graph::TextureHandle info;        // frames accumulated, moments, view distance (SsrTemporalPass)
        graph::TextureHandle normalMask;
    };
    struct Outputs {
        graph::TextureHandle color; // RGBA16F: reflection colour, confidence
    };

    explicit SsrDenoisePass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const SsrDenoiseSettings& settings,
                  const std::string& name = "ssr-denoise") const;

private:
    gpu::ComputePipeline pipeline_;
};

} // namespace glint::passes
