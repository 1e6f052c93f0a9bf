#pragma once
// glint-host's two graphics pipelines (dynamic rendering): the background (full-screen
// triangle, no depth) and the scene (depth test LESS, or GREATER for reversed-Z; writes
// depth), both writing the
// host's three colour targets. Shaders come from the host's own embedded registry.
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::host {

// What the host renders into, in attachment order.
struct TargetFormats {
    std::vector<VkFormat> color; // scene colour, specular weight + roughness, normal + smoothness
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    bool reversedZ = false; // depth cleared to 0, nearer is greater
};

class HostPipelines {
public:
    HostPipelines(VkDevice device, const TargetFormats& formats);
    ~HostPipelines();
    HostPipelines(const HostPipelines&) = delete;
    HostPipelines& operator=(const HostPipelines&) = delete;

    // Set 0: binding 0 the frame uniforms, binding 1 the base colour texture.
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkPipelineLayout layout() const { return layout_; }
    VkPipeline sky() const { return sky_; }
    VkPipeline scene() const { return scene_; }

private:
    VkPipeline create(const char* vertex, const char* fragment, bool sceneGeometry,
                      const TargetFormats& formats);

    VkDevice device_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline sky_ = VK_NULL_HANDLE;
    VkPipeline scene_ = VK_NULL_HANDLE;
};

} // namespace glint::host
