#pragma once
// Forward pass: draws the environment as background, then shades the scene (the same
// model as deferred lighting) into HDR scene color, the environment specular weight +
// roughness (for SSR's composite) and depth. SSR additionally needs the NormalMask
// pre-pass.
#include "common/scene_geometry.h"
#include "graph/blackboard.h"

#include <memory>

namespace glint::passes {

class EnvironmentMap;

class ForwardPass {
public:
    struct Inputs {
        const scene::SceneGpu* scene = nullptr;
        graph::BufferHandle frameUniforms;
        // Shaded with and shown as background; nullptr: the procedural sky. Must outlive
        // the graph's execution.
        const EnvironmentMap* environment = nullptr;
    };
    struct Outputs {
        graph::TextureHandle color;
        graph::TextureHandle specular; // kSpecularFormat
        graph::TextureHandle depth;
    };

    explicit ForwardPass(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs) const;
    // Inputs kScene, kFrameUniforms (kEnvironment if published); publishes kSceneColor,
    // kColor, kSpecular, kDepth.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard) const;

private:
    // The sky and the scene pipeline for the procedural sky, or for an environment map.
    struct Pipelines {
        gpu::GraphicsPipeline sky;
        gpu::GraphicsPipeline scene;
    };
    const Pipelines& pipelinesFor(const EnvironmentMap* environment) const;
    gpu::Context& context_;
    Pipelines procedural_;
    mutable std::unique_ptr<Pipelines> map_; // made when a map is first given
};

} // namespace glint::passes
