// Aliasing through merged slots on lavapipe with synchronization validation (issue 15).
// a and b sit side by side and are read by copies (transfer stage); c, smaller than
// a + b, takes their merged slots and is written by compute; d, as big as a + b, then
// takes the merged slot. The bytes of b beyond c were last read by the copy, so d's first
// barrier must wait for the transfer stage too. Before the memory plan tracked last users
// by byte range, d waited for c alone and the layer reported SYNC-HAZARD-WRITE-AFTER-READ
// at d's layout transition (the GpuTest guard fails the test on it).
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "test_passes.h"

#include <algorithm>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

constexpr uint32_t kW = 64, kH = 64; // RGBA8: a, b, keeper are 16 KiB, c 24 KiB, d 32 KiB

TextureDesc rgba8(uint32_t height) {
    return {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(kW, height), 1, 1};
}

VkImageCopy wholeCopy(uint32_t width, uint32_t height, int32_t dstX) {
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffset = {dstX, 0, 0};
    region.extent = {width, height, 1};
    return region;
}

} // namespace

TEST_F(GpuTest, MergedSlotTakeoverWaitsForEveryEarlierReaderOfItsBytes) {
    auto& ctx = context();
    gpu::ComputePipeline pattern(ctx, glint::testing::testShader("test_pattern.comp"));
    gpu::Image sinkImage(ctx, {"sink", VK_FORMAT_R8G8B8A8_UNORM, 2 * kW, kH, 1, 1,
                               VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    gpu::Image outImage(ctx, {"out", VK_FORMAT_R8G8B8A8_UNORM, kW, 2 * kH, 1, 1,
                              VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    GraphExecutor executor(ctx);
    for (int frame = 0; frame < 2; ++frame) {
        SCOPED_TRACE("frame " + std::to_string(frame));
        RenderGraph g({kW, kH});
        auto a = g.createTexture("a", rgba8(kH));
        auto b = g.createTexture("b", rgba8(kH));
        auto keeper = g.createTexture("keeper", rgba8(kH));
        auto c = g.createTexture("c", rgba8(kH * 3 / 2));
        auto d = g.createTexture("d", rgba8(2 * kH));
        ImportedState state = ImportedState::leftForTransferRead();
        state.hasContent = false;
        auto sink = g.importTexture("sink", sinkImage, state);
        auto out = g.importTexture("out", outImage, state);
        g.addPass(
            "clear", PassKind::Transfer,
            [&](PassBuilder& p) {
                a = p.copyDestination(a);
                b = p.copyDestination(b);
                keeper = p.copyDestination(keeper);
            },
            [&, a, b, keeper](PassContext& pc) {
                const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                const VkClearColorValue grey{{0.5f, 0.5f, 0.5f, 1.0f}};
                for (TextureHandle t : {a, b, keeper})
                    vkCmdClearColorImage(pc.cmd(), pc.image(t).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                         &grey, 1, &all);
            });
        g.addPass(
            "copyAB", PassKind::Transfer,
            [&](PassBuilder& p) {
                p.copySource(a);
                p.copySource(b);
                sink = p.copyDestination(sink);
            },
            [&, a, b, sink](PassContext& pc) {
                const VkImageCopy left = wholeCopy(kW, kH, 0), right = wholeCopy(kW, kH, kW);
                vkCmdCopyImage(pc.cmd(), pc.image(a).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pc.image(sink).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &left);
                vkCmdCopyImage(pc.cmd(), pc.image(b).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pc.image(sink).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &right);
            });
        auto fill = [&](const char* name, TextureHandle& t, uint32_t height) {
            g.addPass(
                name, PassKind::Compute,
                [&](PassBuilder& p) {
                    t = p.writeStorage(t);
                    p.sideEffect();
                },
                [&, t, height](PassContext& pc) {
                    const uint32_t params[3] = {kW, height, 5};
                    pc.bindPipeline(pattern).bind("outImage", t).pushConstants(params).commit();
                    vkCmdDispatch(pc.cmd(), kW / 8, height / 8, 1);
                });
        };
        fill("patternC", c, kH * 3 / 2);
        fill("patternD", d, 2 * kH);
        g.addPass(
            "readOut", PassKind::Transfer,
            [&](PassBuilder& p) {
                p.copySource(d);
                p.copySource(keeper);
                out = p.copyDestination(out);
                sink = p.copyDestination(sink);
            },
            [&, d, keeper, out, sink](PassContext& pc) {
                const VkImageCopy whole = wholeCopy(kW, 2 * kH, 0), left = wholeCopy(kW, kH, 0);
                vkCmdCopyImage(pc.cmd(), pc.image(d).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pc.image(out).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &whole);
                vkCmdCopyImage(pc.cmd(), pc.image(keeper).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pc.image(sink).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &left);
            });
        const CompiledGraph& plan = executor.execute(g);

        // The layout this test is about; if a driver's sizes or alignment change it, the
        // test says so instead of passing without exercising the merged-slot case.
        const auto& res = plan.resources;
        ASSERT_EQ(plan.memory.blocks.size(), 1u);
        ASSERT_EQ(res[b.id].memoryOffset, res[a.id].memorySize);
        ASSERT_EQ(res[c.id].memoryOffset, 0u) << "c takes the merged slots of a and b";
        ASSERT_EQ(res[d.id].memoryOffset, 0u) << "d takes the merged slot after c";
        ASSERT_GT(res[a.id].memorySize + res[b.id].memorySize, res[c.id].memorySize);
        EXPECT_EQ(res[d.id].aliasedAfter, (std::vector<ResourceId>{b.id, c.id}));

        const auto pixels =
            gpu::readImage(ctx, outImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(glint::testing::wrongPatternTexels(pixels), 0u);
        const auto sinkPixels =
            gpu::readImage(ctx, sinkImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(sinkPixels.texel<uint8_t>(kW + 3, 3)[0], 128) << "b's content reached the sink";
    }
}
