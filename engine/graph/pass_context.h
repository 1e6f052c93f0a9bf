#pragma once
// What a pass's execute step sees: the command buffer and the physical resources behind
// its handles. Barriers and render pass begin/end are already recorded by the graph.
#include "graph/render_graph.h"

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {
class Context;
}

namespace glint::graph {

struct PhysicalResource {
    gpu::Image* image = nullptr;
    gpu::Buffer* buffer = nullptr;
};

class PassContext {
public:
    PassContext(gpu::Context& gpu, VkCommandBuffer cmd, const std::vector<PhysicalResource>& resources,
                const PassDecl& pass, Extent renderExtent)
        : gpu_(gpu), cmd_(cmd), resources_(resources), pass_(pass), renderExtent_(renderExtent) {}

    gpu::Context& gpu() const { return gpu_; }
    VkCommandBuffer cmd() const { return cmd_; }
    const std::string& passName() const { return pass_.name; }
    // Size of the attachments of a graphics pass (the viewport the graph set).
    Extent renderExtent() const { return renderExtent_; }

    gpu::Image& image(TextureHandle texture) const;
    VkImageView view(TextureHandle texture) const;
    VkImageView mipView(TextureHandle texture, uint32_t mip) const;
    Extent extent(TextureHandle texture, uint32_t mip = 0) const;
    VkBuffer buffer(BufferHandle buffer) const;

private:
    const PhysicalResource& physical(ResourceId id, const char* what) const;
    gpu::Context& gpu_;
    VkCommandBuffer cmd_;
    const std::vector<PhysicalResource>& resources_;
    const PassDecl& pass_;
    Extent renderExtent_;
};

} // namespace glint::graph
