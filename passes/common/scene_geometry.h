#pragma once
// Shared by the passes that rasterize the scene (G-buffer, forward, normal/mask): the
// pipeline state for scene.vert and the draw loop. Not a pass itself.
#include "gpu/pipeline.h"
#include "graph/pass_context.h"
#include "graph/render_graph.h"
#include "scene/scene_gpu.h"

#include <functional>

namespace glint::passes {

gpu::GraphicsPipelineDesc scenePipelineDesc(const std::string& fragmentShader,
                                            std::vector<VkFormat> colorFormats);

// Adds a pass's own bindings (beyond the uniforms and base colour) to each draw's.
using ExtraBindings = std::function<void(graph::PassBindings&)>;

// Binds the pipeline and draws every instance, pushing per-draw constants and textures.
void drawScene(graph::PassContext& ctx, const scene::SceneGpu& scene, const gpu::GraphicsPipeline& pipeline,
               graph::BufferHandle frameUniforms, const ExtraBindings& extraBindings = {});

// The scene a scene pass draws; throws glint::Error naming the pass when it is missing.
const scene::SceneGpu& requireScene(const scene::SceneGpu* scene, const char* pass);

} // namespace glint::passes
