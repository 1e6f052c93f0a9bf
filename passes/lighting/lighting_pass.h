#pragma once
// Deferred lighting: reads the G-buffer and depth, writes linear HDR scene color.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

namespace glint::passes {

class LightingPass {
public:
    struct Inputs {
        graph::TextureHandle albedo;
        graph::TextureHandle material;
        graph::TextureHandle normalMask;
        graph::TextureHandle depth;
        graph::BufferHandle frameUniforms;
    };

    explicit LightingPass(gpu::Context& context);
    graph::TextureHandle addTo(graph::RenderGraph& graph, const Inputs& inputs) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
