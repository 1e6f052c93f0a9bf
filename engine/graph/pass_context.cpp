#include "graph/pass_context.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"

#include <algorithm>

namespace glint::graph {

const PhysicalResource& PassContext::physical(ResourceId id, const char* what) const {
    const bool declared = std::any_of(pass_.accesses.begin(), pass_.accesses.end(),
                                      [&](const AccessDecl& a) { return a.resource == id; });
    if (id >= resources_.size() || !declared)
        throw Error("render graph: pass '" + pass_.name + "' asks for a " + what +
                    " it did not declare in its setup");
    return resources_[id];
}

gpu::Image& PassContext::image(TextureHandle texture) const {
    const PhysicalResource& p = physical(texture.id, "texture");
    if (!p.image)
        throw Error("render graph: pass '" + pass_.name + "' asks for a texture, but the handle is a buffer");
    return *p.image;
}

VkImageView PassContext::view(TextureHandle texture) const {
    return image(texture).view();
}
VkImageView PassContext::mipView(TextureHandle texture, uint32_t mip) const {
    return image(texture).mipView(mip);
}

Extent PassContext::extent(TextureHandle texture, uint32_t mip) const {
    const VkExtent2D e = image(texture).mipExtent(mip);
    return {e.width, e.height};
}

VkBuffer PassContext::buffer(BufferHandle buffer) const {
    const PhysicalResource& p = physical(buffer.id, "buffer");
    if (!p.buffer)
        throw Error("render graph: pass '" + pass_.name + "' asks for a buffer, but the handle is a texture");
    return p.buffer->handle();
}

UploadedRange PassContext::uploadUniform(const void* data, VkDeviceSize bytes) const {
    if (!uploads_)
        throw Error("render graph: pass '" + pass_.name + "' uploads uniforms outside an executed frame");
    return uploads_->upload(data, bytes);
}

} // namespace glint::graph
