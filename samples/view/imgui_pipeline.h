#pragma once
// The graphics pipeline ImGui's draw lists need: ImDrawVert input, ImGui's alpha
// blending, a scissor per draw (dynamic, as in every gpu::GraphicsPipeline), dynamic
// rendering onto one colour format.
#include "gpu/pipeline.h"

#include <vulkan/vulkan.h>

namespace glint::view {

struct ImGuiTransform { // imgui.vert's push constants
    float scale[2];
    float translate[2];
};

gpu::GraphicsPipelineDesc imguiPipelineDesc(VkFormat colorFormat);

} // namespace glint::view
