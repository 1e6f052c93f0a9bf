#pragma once
// Composite/tonemap: linear HDR scene color to an 8-bit sRGB output image.
#include "gpu/pipeline.h"
#include "graph/blackboard.h"
#include "graph/render_graph.h"

#include <string>

namespace glint::passes {

struct CompositeSettings {
    float exposure = 1.0f; // pushed as composite.frag's CompositeParams
};

class CompositePass {
public:
    struct Inputs {
        graph::TextureHandle color;  // linear HDR
        graph::TextureHandle target; // R8G8B8A8_SRGB (typically imported)
    };
    struct Outputs {
        graph::TextureHandle target; // the target's new version
    };

    explicit CompositePass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const CompositeSettings& settings = {},
                  const std::string& name = "composite") const;
    // Inputs kColor, kOutput; publishes kOutput.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard,
                  const CompositeSettings& settings = {}) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
