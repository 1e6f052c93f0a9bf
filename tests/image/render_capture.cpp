#include "render_capture.h"

#include "graph/pass_context.h"

#include <vector>

namespace glint::testing {

// Copies a graph texture (every mip) into an imported image so the test can read it.
void Capture::add(gpu::Context& ctx, graph::RenderGraph& graph, graph::TextureHandle source, VkFormat format,
                  const std::string& name, uint32_t mipCount) {
    const graph::Extent e = graph.desc().outputExtent;
    mips = mipCount;
    image = std::make_unique<gpu::Image>(
        ctx, gpu::ImageDesc{name, format, e.width, e.height, mipCount, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    auto target = graph.importTexture(name, *image, graph::ImportedState::leftForTransferRead());
    graph.addPass(
        "capture-" + name, graph::PassKind::Transfer,
        [&](graph::PassBuilder& b) {
            b.copySource(source);
            target = b.copyDestination(target);
        },
        [source, target, format, mipCount](graph::PassContext& pc) {
            const VkImageAspectFlags aspect =
                format == VK_FORMAT_D32_SFLOAT ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
            std::vector<VkImageCopy> regions(mipCount);
            for (uint32_t m = 0; m < mipCount; ++m) {
                regions[m].srcSubresource = regions[m].dstSubresource = {aspect, m, 0, 1};
                const graph::Extent me = pc.extent(source, m);
                regions[m].extent = {me.width, me.height, 1};
            }
            vkCmdCopyImage(pc.cmd(), pc.image(source).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           pc.image(target).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, mipCount,
                           regions.data());
        });
}

gpu::HostImage Capture::read(gpu::Context& ctx, uint32_t mip) const {
    if (!image)
        return {};
    return gpu::readImage(ctx, *image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, mip);
}

} // namespace glint::testing
