#pragma once
// Shared by the passes that rasterize the scene (G-buffer, forward, normal/mask): the
// pipeline state for scene.vert and the draw loop. Not a pass itself.
#include "gpu/pipeline.h"
#include "graph/pass_context.h"
#include "graph/render_graph.h"
#include "scene/scene_gpu.h"

#include <functional>

namespace glint::passes {

// What scene passes need from the frame: the uploaded scene and the frame uniforms.
struct SceneInputs {
    const scene::SceneGpu& scene;
    graph::BufferHandle frameUniforms;
};

gpu::GraphicsPipelineDesc scenePipelineDesc(const std::string& fragmentShader,
                                            std::vector<VkFormat> colorFormats);

// Adds a pass's own bindings (beyond the uniforms and base colour) to each material's descriptors.
using ExtraBindings = std::function<void(gpu::DescriptorWriter&)>;

// Binds the pipeline and draws every instance, pushing per-draw constants and textures.
void drawScene(graph::PassContext& ctx, const scene::SceneGpu& scene, const gpu::GraphicsPipeline& pipeline,
               VkBuffer frameUniforms, const ExtraBindings& extraBindings = {});

} // namespace glint::passes
