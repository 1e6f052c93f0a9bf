#pragma once
// Vignette: darkens the frame's HDR colour towards the corners (docs/PASSES.md's example).
#include "common/frame_entries.h" // the blackboard keys, the graph's handles
#include "gpu/pipeline.h"

namespace glint::passes {

struct VignetteSettings {  // pushed as vignette.comp's VignetteParams
    float strength = 0.5f; // how much darker the corners get (0: none, 1: black)
    float radius = 0.5f;   // where the darkening starts (0: centre, 1: corners)
};

class VignettePass {
public:
    struct Inputs {
        graph::TextureHandle color; // linear HDR (kSceneColorFormat)
    };
    struct Outputs {
        graph::TextureHandle color; // the same, vignetted
    };
    explicit VignettePass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const VignetteSettings& settings) const;
    // Inputs kColor; publishes kColor.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& bb, const VignetteSettings& settings) const;

private:
    gpu::ComputePipeline pipeline_;
};

} // namespace glint::passes
