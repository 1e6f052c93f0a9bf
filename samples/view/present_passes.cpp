#include "present_passes.h"

#include "core/error.h"
#include "gpu/image.h"
#include "graph/pass_context.h"

#include <cstring>

namespace glint::view {

using namespace graph;

TextureHandle addPresentBlit(RenderGraph& graph, TextureHandle source, TextureHandle swapchain) {
    graph.addPass(
        "present-blit", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.copySource(source);
            swapchain = b.copyDestination(swapchain);
        },
        [source, target = swapchain](PassContext& ctx) {
            const Extent e = ctx.extent(source);
            VkImageBlit region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.dstSubresource = region.srcSubresource;
            region.srcOffsets[1] = {int32_t(e.width), int32_t(e.height), 1};
            region.dstOffsets[1] = region.srcOffsets[1];
            // Same size and both sRGB: nearest filtering keeps every encoded value.
            vkCmdBlitImage(ctx.cmd(), ctx.image(source).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           ctx.image(target).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                           VK_FILTER_NEAREST);
        });
    return swapchain;
}

BufferHandle addScreenshotCopy(RenderGraph& graph, TextureHandle image, BufferHandle readback) {
    graph.addPass(
        "screenshot-copy", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.copySource(image);
            readback = b.write(readback, Access::TransferDst);
        },
        [image, readback](PassContext& ctx) {
            const Extent e = ctx.extent(image);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {e.width, e.height, 1};
            vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(image).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   ctx.buffer(readback), 1, &region);
        });
    return readback;
}

io::Rgba8Image screenshotImage(const gpu::Buffer& readback, VkFormat format, VkExtent2D extent) {
    const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
    if (!bgra && format != VK_FORMAT_R8G8B8A8_SRGB && format != VK_FORMAT_R8G8B8A8_UNORM)
        throw Error("screenshot: unsupported swapchain format " + std::to_string(format));
    io::Rgba8Image image{extent.width, extent.height, {}};
    image.pixels.resize(std::size_t(extent.width) * extent.height * 4);
    if (readback.size() < image.pixels.size())
        throw Error("screenshot: readback buffer smaller than the image");
    std::memcpy(image.pixels.data(), readback.mapped(), image.pixels.size());
    if (bgra)
        for (std::size_t i = 0; i < image.pixels.size(); i += 4)
            std::swap(image.pixels[i], image.pixels[i + 2]);
    // The swapchain is presented opaque; keep PNGs opaque too whatever ImGui left in alpha.
    for (std::size_t i = 3; i < image.pixels.size(); i += 4)
        image.pixels[i] = 255;
    return image;
}

} // namespace glint::view
