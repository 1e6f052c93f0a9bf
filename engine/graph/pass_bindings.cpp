#include "graph/pass_bindings.h"

#include "core/error.h"
#include "gpu/image.h"
#include "graph/detail/access_info.h"
#include "graph/pass_context.h"

#include <algorithm>

namespace glint::graph {
namespace {

bool fits(VkDescriptorType type, Access access) {
    switch (type) {
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
        return access == Access::SampledRead;
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
        return access == Access::StorageRead || access == Access::StorageWrite ||
               access == Access::StorageReadWrite;
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
        return access == Access::UniformRead;
    default:
        return false;
    }
}

bool isImage(VkDescriptorType type) {
    return type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER || type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
}

} // namespace

PassBindings::PassBindings(const PassContext& ctx, const gpu::Pipeline& pipeline)
    : ctx_(ctx), pipeline_(pipeline), slots_(pipeline.shaderInterface().bindings.size()) {
    vkCmdBindPipeline(ctx.cmd(), pipeline.bindPoint(), pipeline.handle());
}

void PassBindings::fail(const gpu::ShaderBinding* binding, const std::string& problem) const {
    std::string where = "pass '" + ctx_.pass_.name + "', shader '" + pipeline_.shaderInterface().shader + "'";
    if (binding)
        where += ", binding '" + binding->name + "' (binding " + std::to_string(binding->binding) + ", " +
                 gpu::descriptorTypeName(binding->type) + ")";
    throw Error(where + ": " + problem);
}

std::size_t PassBindings::slotFor(std::string_view name, const char* what) {
    const auto& bindings = pipeline_.shaderInterface().bindings;
    for (std::size_t i = 0; i < bindings.size(); ++i) {
        if (bindings[i].name != name)
            continue;
        const bool image = isImage(bindings[i].type);
        if (image != (std::string_view(what) == "texture"))
            fail(&bindings[i], std::string("bound to a ") + what + "; the shader declares " +
                                   (image ? "an image" : "a buffer"));
        return i;
    }
    fail(nullptr, "binds '" + std::string(name) + "', which the shader does not declare (it declares: " +
                      pipeline_.shaderInterface().describe() + ")");
}

VkImageLayout PassBindings::declaredLayout(std::size_t slot, TextureHandle texture, uint32_t mip) const {
    const gpu::ShaderBinding& binding = pipeline_.shaderInterface().bindings[slot];
    const PassDecl& pass = ctx_.pass_;
    std::optional<VkImageLayout> layout;
    bool declared = false;
    for (const AccessDecl& a : pass.accesses) {
        if (a.resource != texture.id)
            continue;
        declared = true;
        const bool covers = mip == kAllMips || a.range.mipCount == kAllMips ||
                            (mip >= a.range.baseMip && mip < a.range.baseMip + a.range.mipCount);
        if (!covers)
            continue;
        if (!fits(binding.type, a.access))
            fail(&binding, std::string("bound to a texture the pass declared as ") + accessName(a.access) +
                               " in its setup");
        // The barrier plan puts each mip in the layout of the pass's last access to it.
        const VkImageLayout l = accessInfo(a.access, pass.kind, ResourceKind::Texture).layout;
        if (mip == kAllMips && layout && *layout != l)
            fail(&binding, "the pass declared the texture's mips in different layouts; bind one mip "
                           "(bindMip)");
        layout = l;
    }
    if (!declared || !layout)
        fail(&binding, "bound to a texture the pass did not declare in its setup" +
                           std::string(declared ? " at that mip" : ""));
    return *layout;
}

PassBindings& PassBindings::bind(std::string_view name, TextureHandle texture, gpu::SamplerKind sampler) {
    const std::size_t i = slotFor(name, "texture");
    Slot& s = slots_[i];
    s.layout = declaredLayout(i, texture, kAllMips);
    s.views = {ctx_.view(texture)};
    s.sampler = ctx_.gpu().sampler(sampler);
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bindMip(std::string_view name, TextureHandle texture, uint32_t mip) {
    const std::size_t i = slotFor(name, "texture");
    Slot& s = slots_[i];
    s.layout = declaredLayout(i, texture, mip);
    s.views = {ctx_.mipView(texture, mip)};
    s.sampler = ctx_.gpu().sampler(gpu::SamplerKind::NearestClamp);
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bindMipChain(std::string_view name, TextureHandle texture) {
    const std::size_t i = slotFor(name, "texture");
    const gpu::ShaderBinding& binding = pipeline_.shaderInterface().bindings[i];
    if (binding.type != VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)
        fail(&binding, "bindMipChain fills an arrayed storage image");
    Slot& s = slots_[i];
    s.layout = declaredLayout(i, texture, kAllMips);
    const uint32_t mips = ctx_.image(texture).desc().mipLevels;
    s.views.clear();
    for (uint32_t e = 0; e < binding.count; ++e)
        s.views.push_back(ctx_.mipView(texture, std::min(e, mips - 1)));
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bind(std::string_view name, BufferHandle buffer) {
    const std::size_t i = slotFor(name, "buffer");
    const gpu::ShaderBinding& binding = pipeline_.shaderInterface().bindings[i];
    const auto& accesses = ctx_.pass_.accesses;
    const auto a = std::find_if(accesses.rbegin(), accesses.rend(),
                                [&](const AccessDecl& d) { return d.resource == buffer.id; });
    if (a == accesses.rend())
        fail(&binding, "bound to a buffer the pass did not declare in its setup");
    if (!fits(binding.type, a->access))
        fail(&binding, std::string("bound to a buffer the pass declared as ") + accessName(a->access) +
                           " in its setup");
    Slot& s = slots_[i];
    s.buffer = ctx_.buffer(buffer);
    s.offset = 0;
    s.range = VK_WHOLE_SIZE;
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bind(std::string_view name, const UploadedRange& range) {
    const std::size_t i = slotFor(name, "buffer");
    if (pipeline_.shaderInterface().bindings[i].type != VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
        fail(&pipeline_.shaderInterface().bindings[i], "bound to uploaded uniforms");
    Slot& s = slots_[i];
    s.buffer = range.buffer;
    s.offset = range.offset;
    s.range = range.size;
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bindExternal(std::string_view name, VkImageView view, VkImageLayout layout,
                                         gpu::SamplerKind sampler) {
    const std::size_t i = slotFor(name, "texture");
    Slot& s = slots_[i];
    s.layout = layout;
    s.views = {view};
    s.sampler = ctx_.gpu().sampler(sampler);
    s.bound = true;
    return *this;
}

PassBindings& PassBindings::bindExternal(std::string_view name, VkImageView view, VkImageLayout layout,
                                         VkSampler sampler) {
    bindExternal(name, view, layout);
    slots_[slotFor(name, "texture")].sampler = sampler;
    return *this;
}

PassBindings& PassBindings::pushConstants(const void* data, uint32_t bytes) {
    const uint32_t declared = pipeline_.shaderInterface().pushConstantBytes;
    if (bytes != declared)
        fail(nullptr, "pushes " + std::to_string(bytes) + " bytes of push constants; the shader's block is " +
                          std::to_string(declared) + " bytes");
    vkCmdPushConstants(ctx_.cmd(), pipeline_.layout(), pipeline_.stages(), 0, bytes, data);
    return *this;
}

PassBindings& PassBindings::commit() {
    const auto& bindings = pipeline_.shaderInterface().bindings;
    gpu::DescriptorWriter writer;
    for (std::size_t i = 0; i < bindings.size(); ++i) {
        const gpu::ShaderBinding& b = bindings[i];
        const Slot& s = slots_[i];
        if (!s.bound)
            fail(&b, "not bound; every binding the shader declares must be");
        switch (b.type) {
        case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
            if (b.count != 1)
                fail(&b, "arrays of sampled images are not supported");
            writer.sampledImage(b.binding, s.views[0], s.sampler, s.layout);
            break;
        case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
            if (s.views.size() != b.count)
                fail(&b, "an array of " + std::to_string(b.count) + " images bound to " +
                             std::to_string(s.views.size()) + " (bindMipChain fills arrays)");
            if (b.count == 1)
                writer.storageImage(b.binding, s.views[0], s.layout);
            else
                writer.storageImageArray(b.binding, s.views.data(), b.count, s.layout);
            break;
        case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
            writer.uniformBuffer(b.binding, s.buffer, s.offset, s.range);
            break;
        default:
            writer.storageBuffer(b.binding, s.buffer, s.offset, s.range);
            break;
        }
    }
    if (!bindings.empty())
        writer.push(ctx_.gpu(), ctx_.cmd(), pipeline_.bindPoint(), pipeline_.layout());
    return *this;
}

} // namespace glint::graph
