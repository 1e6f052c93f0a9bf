#pragma once
// Deferred lighting: reads the G-buffer and depth, writes linear HDR scene color and the
// environment specular weight + roughness that SSR's composite needs.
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

    struct Outputs {
        graph::TextureHandle color;
        graph::TextureHandle specular; // kSpecularFormat
    };

    explicit LightingPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs) const;

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace glint::passes
