// A consumer of the installed (or add_subdirectory) glint: uploads a depth buffer of its
// own, builds glint's Hi-Z pyramid on it and checks level 0 and the 1x1 top level.
#include "consumer_check.h"

#include <algorithm>
#include <glint/gpu/buffer.h>
#include <glint/gpu/image.h>
#include <glint/gpu/readback.h>
#include <glint/graph/compiler.h>
#include <glint/graph/executor.h>
#include <glint/graph/pass_context.h>
#include <glint/hiz/hiz_pass.h>
#include <vector>

using namespace glint;
using namespace glint::graph;

namespace {
constexpr uint32_t kW = 32, kH = 16;
float depthAt(uint32_t x, uint32_t y) {
    return 0.2f + 0.07f * float((x * 7 + y * 3 + 1) % 10);
}

void copyLevel(RenderGraph& g, TextureHandle pyramid, uint32_t mip, TextureHandle& out) {
    g.addPass(
        "export-mip" + std::to_string(mip), PassKind::Transfer,
        [&](PassBuilder& b) {
            b.copySource(pyramid);
            out = b.copyDestination(out);
        },
        [pyramid, out, mip](PassContext& pc) {
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, 1};
            region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            const Extent e = pc.extent(out);
            region.extent = {e.width, e.height, 1};
            vkCmdCopyImage(pc.cmd(), pc.image(pyramid).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           pc.image(out).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
}
} // namespace

int main() {
    auto context = makeValidatedContext();
    gpu::Context& ctx = *context;
    std::vector<float> depth;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x)
            depth.push_back(depthAt(x, y));
    gpu::Buffer staging(ctx, depth.size() * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload);
    staging.upload(depth.data(), depth.size() * 4);
    gpu::Image level0(ctx, {"level0", VK_FORMAT_R32_SFLOAT, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    gpu::Image top(ctx, {"top", VK_FORMAT_R32_SFLOAT, 1, 1, 1, 1,
                         VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const passes::HiZPass hiz(ctx);
    {
        RenderGraph g({kW, kH});
        auto d = g.createTexture("depth", {VK_FORMAT_D32_SFLOAT});
        auto source = g.importBuffer("depth-staging", staging, ImportedState::hostWritten());
        g.addPass(
            "upload-depth", PassKind::Transfer,
            [&](PassBuilder& b) {
                b.read(source, Access::TransferSrc);
                d = b.copyDestination(d);
            },
            [source, d](PassContext& pc) {
                VkBufferImageCopy region{};
                region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
                region.imageExtent = {kW, kH, 1};
                vkCmdCopyBufferToImage(pc.cmd(), pc.buffer(source), pc.image(d).handle(),
                                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            });
        const TextureHandle pyramid = hiz.addTo(g, {.depth = d}).pyramid;
        const uint32_t levels = textureMips(g.desc(), g.desc().resources[pyramid.id]);
        auto out0 = g.importTexture("level0", level0, ImportedState::leftForTransferRead());
        auto outTop = g.importTexture("top", top, ImportedState::leftForTransferRead());
        copyLevel(g, pyramid, 0, out0);
        copyLevel(g, pyramid, levels - 1, outTop);
        GraphExecutor executor(ctx);
        executor.execute(g);
    }
    const auto read0 = gpu::readImage(ctx, level0, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    const auto readTop = gpu::readImage(ctx, top, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x)
            wrong += *read0.texel<float>(x, y) != depthAt(x, y);
    wrong += *readTop.texel<float>(0, 0) != *std::min_element(depth.begin(), depth.end());
    return report("glint-consumer", ctx, wrong, "Hi-Z level 0 and top level");
}
