// Imports of a host renderer's raw Vulkan objects. They become non-owning gpu::Image /
// gpu::Buffer wrappers so the executor and PassContext treat them like any import.
#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/render_graph.h"

namespace glint::graph {

TextureHandle RenderGraph::importTexture(std::string_view name, const ExternalImage& image,
                                         const ImportedState& state) {
    if (image.image == VK_NULL_HANDLE || image.view == VK_NULL_HANDLE)
        throw Error("render graph: external image '" + std::string(name) +
                    "' needs a VkImage and a VkImageView");
    if (image.format == VK_FORMAT_UNDEFINED || image.extent.width == 0 || image.extent.height == 0 ||
        image.mipLevels == 0 || image.arrayLayers == 0)
        throw Error("render graph: external image '" + std::string(name) +
                    "' needs its format, a non-zero extent, mip count and layer count");
    if (image.mipLevels > 1 && !image.mipViews.empty() && image.mipViews.size() != image.mipLevels)
        throw Error("render graph: external image '" + std::string(name) + "' has " +
                    std::to_string(image.mipLevels) + " mips but " + std::to_string(image.mipViews.size()) +
                    " mip views");
    gpu::ImageDesc desc;
    desc.name = std::string(name);
    desc.format = image.format;
    desc.width = image.extent.width;
    desc.height = image.extent.height;
    desc.mipLevels = image.mipLevels;
    desc.arrayLayers = image.arrayLayers;
    desc.usage = image.usage;
    auto wrapper =
        std::make_shared<gpu::Image>(VK_NULL_HANDLE, desc, image.image, image.view,
                                     image.mipLevels > 1 ? image.mipViews : std::vector<VkImageView>{});
    const TextureHandle handle = importTexture(name, *wrapper, state);
    externalImages_.push_back(std::move(wrapper));
    return handle;
}

BufferHandle RenderGraph::importBuffer(std::string_view name, const ExternalBuffer& buffer,
                                       const ImportedState& state) {
    if (buffer.buffer == VK_NULL_HANDLE || buffer.size == 0)
        throw Error("render graph: external buffer '" + std::string(name) +
                    "' needs a VkBuffer and its size in bytes");
    auto wrapper = std::make_shared<gpu::Buffer>(VK_NULL_HANDLE, buffer.buffer, buffer.size);
    const BufferHandle handle = importBuffer(name, *wrapper, state);
    externalBuffers_.push_back(std::move(wrapper));
    return handle;
}

} // namespace glint::graph
