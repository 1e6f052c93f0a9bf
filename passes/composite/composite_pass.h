#pragma once
// Composite/tonemap: linear HDR scene color to an 8-bit sRGB output image.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

#include <string>

namespace glint::passes {

struct CompositeSettings {
    float exposure = 1.0f;
};

class CompositePass {
public:
    explicit CompositePass(gpu::Context& context);
    // `output` must be an R8G8B8A8_SRGB texture (typically imported); returns its new version.
    graph::TextureHandle addTo(graph::RenderGraph& graph, graph::TextureHandle hdr,
                               graph::TextureHandle output, const CompositeSettings& settings = {},
                               const std::string& name = "composite") const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
