#include "test_passes.h"

#include "gpu/image.h"
#include "gpu_test.h"
#include "graph/pass_context.h"

namespace glint::testing {

using namespace graph;

namespace {
void dispatch2d(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}
} // namespace

TestPipelines::TestPipelines(gpu::Context& context)
    : pattern(context, testShader("test_pattern.comp"), {}, "test_pattern.comp"),
      invert(context, testShader("test_invert.comp"), {}, "test_invert.comp") {}

TextureHandle addPatternPass(RenderGraph& graph, const gpu::ComputePipeline& pattern, TextureHandle target,
                             uint32_t seed, const char* name) {
    graph.addPass(
        name, PassKind::Compute, [&](PassBuilder& b) { target = b.writeStorage(target); },
        [&pattern, target, seed](PassContext& pc) {
            const Extent e = pc.extent(target);
            const uint32_t params[3] = {e.width, e.height, seed};
            pc.bindPipeline(pattern).bind("outImage", target).pushConstants(params).commit();
            dispatch2d(pc.cmd(), e);
        });
    return target;
}

TextureHandle addInvertPass(RenderGraph& graph, const gpu::ComputePipeline& invert, TextureHandle source,
                            TextureHandle target, const char* name) {
    graph.addPass(
        name, PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(source);
            target = b.writeStorage(target);
        },
        [&invert, source, target](PassContext& pc) {
            pc.bindPipeline(invert).bind("source", source).bind("destination", target).commit();
            dispatch2d(pc.cmd(), pc.extent(target));
        });
    return target;
}

TextureHandle addCopyOut(RenderGraph& graph, TextureHandle source, TextureHandle target, const char* name) {
    graph.addPass(
        name, PassKind::Transfer,
        [&](PassBuilder& b) {
            b.copySource(source);
            target = b.copyDestination(target);
        },
        [source, target](PassContext& pc) {
            const Extent e = pc.extent(source);
            VkImageCopy region{};
            region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.extent = {e.width, e.height, 1};
            vkCmdCopyImage(pc.cmd(), pc.image(source).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           pc.image(target).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    return target;
}

std::size_t wrongPatternTexels(const gpu::HostImage& img, uint32_t seed) {
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
            const uint8_t* t = img.texel<uint8_t>(x, y);
            wrong += t[0] != uint8_t((x * 7 + seed) & 255) || t[1] != uint8_t((y * 13) & 255) ||
                     t[2] != uint8_t((x ^ y) & 255) || t[3] != 255;
        }
    return wrong;
}

} // namespace glint::testing
