#pragma once
// The graphics pipeline ImGui's draw lists need: ImDrawVert input, alpha blending,
// dynamic scissor, dynamic rendering onto one colour format. gpu::GraphicsPipeline has no
// blending (no glint pass blends), so the viewer builds this one itself.
#include "gpu/pipeline.h"

#include <span>
#include <vulkan/vulkan.h>

namespace glint::view {

struct ImGuiTransform {
    float scale[2];
    float translate[2];
};

class ImGuiPipeline {
public:
    ImGuiPipeline(gpu::Context& context, VkFormat colorFormat);
    ~ImGuiPipeline();
    ImGuiPipeline(const ImGuiPipeline&) = delete;
    ImGuiPipeline& operator=(const ImGuiPipeline&) = delete;

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_.handle(); }
    VkFormat colorFormat() const { return format_; }

private:
    VkDevice device_;
    VkFormat format_;
    gpu::PipelineLayout layout_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

} // namespace glint::view
