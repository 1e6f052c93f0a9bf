#pragma once
// What a pass's execute step sees: the command buffer and the physical resources behind
// its handles. Barriers and render pass begin/end are already recorded by the graph.
#include "graph/pass_bindings.h"
#include "graph/render_graph.h"

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {
class Context;
}

namespace glint::graph {

// Per-frame constant data a pass writes at record time (camera matrices, settings): it
// lives in the frame slot's host-visible ring, so a frame still in flight keeps its own.
struct UploadedRange {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
};

class FrameUploads {
public:
    virtual ~FrameUploads() = default;
    virtual UploadedRange upload(const void* data, VkDeviceSize bytes) = 0;
};

struct PhysicalResource {
    gpu::Image* image = nullptr;
    gpu::Buffer* buffer = nullptr;
};

class PassContext {
public:
    PassContext(gpu::Context& gpu, VkCommandBuffer cmd, const std::vector<PhysicalResource>& resources,
                const PassDecl& pass, FrameUploads* uploads = nullptr)
        : gpu_(gpu), cmd_(cmd), resources_(resources), pass_(pass), uploads_(uploads) {}

    gpu::Context& gpu() const { return gpu_; }
    VkCommandBuffer cmd() const { return cmd_; }
    // Binds `pipeline` and returns its bindings, filled by the shader's names
    // (graph/pass_bindings.h) and pushed by commit().
    PassBindings bindPipeline(const gpu::Pipeline& pipeline) const { return PassBindings(*this, pipeline); }

    gpu::Image& image(TextureHandle texture) const;
    VkImageView view(TextureHandle texture) const;
    VkImageView mipView(TextureHandle texture, uint32_t mip) const;
    Extent extent(TextureHandle texture, uint32_t mip = 0) const;
    VkBuffer buffer(BufferHandle buffer) const;
    // Copies `bytes` into this frame's uniform ring (never reused while the frame is in
    // flight) and returns where, for a uniform-buffer descriptor.
    UploadedRange uploadUniform(const void* data, VkDeviceSize bytes) const;
    template <class T> UploadedRange uploadUniform(const T& value) const {
        return uploadUniform(&value, sizeof(T));
    }

private:
    friend class PassBindings;
    const PhysicalResource& physical(ResourceId id, const char* what) const;
    gpu::Context& gpu_;
    VkCommandBuffer cmd_;
    const std::vector<PhysicalResource>& resources_;
    const PassDecl& pass_;
    FrameUploads* uploads_;
};

} // namespace glint::graph
