#pragma once
// Deferred lighting: reads the G-buffer and depth, writes linear HDR scene color and the
// environment specular weight + roughness that SSR's composite needs.
#include "gpu/pipeline.h"
#include "graph/blackboard.h"
#include "graph/render_graph.h"

#include <memory>

namespace glint::passes {

class EnvironmentMap;

class LightingPass {
public:
    struct Inputs {
        graph::TextureHandle albedo;
        graph::TextureHandle material;
        graph::TextureHandle normalMask;
        graph::TextureHandle depth;
        graph::BufferHandle frameUniforms;
        // The environment to shade with and show as background; nullptr: the procedural sky.
        // Must outlive the graph's execution.
        const EnvironmentMap* environment = nullptr;
    };
    struct Outputs {
        graph::TextureHandle color;
        graph::TextureHandle specular; // kSpecularFormat
    };

    explicit LightingPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs) const;
    // Inputs kAlbedo, kMaterial, kNormalMask, kDepth, kFrameUniforms; publishes
    // kSceneColor, kColor and kSpecular.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard) const;

private:
    const gpu::GraphicsPipeline& pipelineFor(const EnvironmentMap* environment) const;
    gpu::Context& context_;
    gpu::GraphicsPipeline pipeline_;                             // the procedural sky
    mutable std::unique_ptr<gpu::GraphicsPipeline> mapPipeline_; // made when a map is first given
};

} // namespace glint::passes
