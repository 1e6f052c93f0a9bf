#pragma once
// glint-host's own forward renderer: per frame slot a uniform buffer and descriptor set,
// the background and scene draws into the host's targets in one dynamic-rendering pass,
// with the host's own barriers in front of it (this is the host's code, not a glint pass).
#include "host_pipelines.h"
#include "host_scene.h"
#include "host_targets.h"
#include "host_vulkan.h"
#include "scene/frame_uniforms.h"

#include <vector>

namespace glint::host {

class HostForward {
public:
    HostForward(const HostVulkan& vulkan, const HostTargets& targets, uint32_t slots);
    ~HostForward();
    HostForward(const HostForward&) = delete;
    HostForward& operator=(const HostForward&) = delete;

    // Writes the slot's uniforms (its previous frame has completed: the caller waited on
    // the slot's fence) and records the barriers and draws into `cmd`. Afterwards the
    // colour targets are in COLOR_ATTACHMENT_OPTIMAL, depth in targets.depthLayout(),
    // written by the attachment stages: the state they are imported into glint with.
    void record(VkCommandBuffer cmd, uint32_t slot, const HostTargets& targets, const HostScene& scene,
                const scene::FrameUniforms& uniforms);

private:
    VkDevice device_;
    HostPipelines pipelines_;
    HostImage white_; // the base colour texture every material samples (none has its own)
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    std::vector<HostBuffer> uniforms_;  // per slot
    std::vector<VkDescriptorSet> sets_; // per slot
};

} // namespace glint::host
