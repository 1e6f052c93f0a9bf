#pragma once
// Binding a pass's resources to its pipeline by the shader's own names:
//
//   ctx.bindPipeline(pipeline_)
//       .bind("sceneColorTexture", in.sceneColor)
//       .bind("outputImage", out.color)
//       .commit();
//
// The descriptor type, binding number and array size come from the shader's reflection;
// the image layout is the one the graph's plan gives the pass's declared access. A name
// the shader does not declare, a handle whose declared access does not fit the binding
// (a sampled texture on a storage image, a buffer on an image), or a binding left unbound
// at commit() is a glint::Error naming the pass, the shader and the binding.
#include "gpu/context.h"
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

#include <string_view>
#include <vector>

namespace glint::graph {

class PassContext;
struct UploadedRange;

class PassBindings {
public:
    // The whole texture (every mip the pass declared, in one layout).
    PassBindings& bind(std::string_view name, TextureHandle texture,
                       gpu::SamplerKind sampler = gpu::SamplerKind::NearestClamp);
    // One mip through a single-mip view.
    PassBindings& bindMip(std::string_view name, TextureHandle texture, uint32_t mip);
    // An arrayed storage-image binding, element i = mip i. Elements past the texture's last
    // mip repeat the last mip, so that every element is a valid descriptor; the shader
    // must not touch them.
    PassBindings& bindMipChain(std::string_view name, TextureHandle texture);
    // A uniform or storage buffer, whole.
    PassBindings& bind(std::string_view name, BufferHandle buffer);
    // This frame's uploaded uniforms (PassContext::uploadUniform).
    PassBindings& bind(std::string_view name, const UploadedRange& range);
    // An image outside the graph (a scene's material textures, a UI font atlas), which its
    // owner keeps in `layout` for as long as passes sample it.
    PassBindings& bindExternal(std::string_view name, VkImageView view, VkImageLayout layout,
                               gpu::SamplerKind sampler = gpu::SamplerKind::LinearRepeat);
    PassBindings& bindExternal(std::string_view name, VkImageView view, VkImageLayout layout,
                               VkSampler sampler);

    // Records vkCmdPushConstants for every stage of the pipeline; `bytes` must be the size
    // of the shader's push-constant block.
    template <class T> PassBindings& pushConstants(const T& value) {
        return pushConstants(&value, static_cast<uint32_t>(sizeof(T)));
    }
    PassBindings& pushConstants(const void* data, uint32_t bytes);

    // Pushes the descriptors; every binding the shader declares must be bound. The
    // bindings stay, so a draw loop can rebind one name and commit again.
    PassBindings& commit();

private:
    friend class PassContext;
    PassBindings(const PassContext& ctx, const gpu::Pipeline& pipeline);
    struct Slot {
        bool bound = false;
        VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
        VkSampler sampler = VK_NULL_HANDLE;
        std::vector<VkImageView> views;
        VkBuffer buffer = VK_NULL_HANDLE;
        VkDeviceSize offset = 0;
        VkDeviceSize range = VK_WHOLE_SIZE;
    };
    std::size_t slotFor(std::string_view name, const char* what);
    // The layout the plan gives `texture` in this pass (mip kAllMips: every declared mip),
    // after checking the pass declared an access that fits the binding's descriptor type.
    VkImageLayout declaredLayout(std::size_t slot, TextureHandle texture, uint32_t mip) const;
    [[noreturn]] void fail(const gpu::ShaderBinding* binding, const std::string& problem) const;

    const PassContext& ctx_;
    const gpu::Pipeline& pipeline_;
    std::vector<Slot> slots_; // by index into the shader interface's bindings
};

} // namespace glint::graph
