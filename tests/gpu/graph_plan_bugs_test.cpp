// GPU reproducers of issue #17's plan bugs, on lavapipe with synchronization validation
// (the GpuTest guard fails on any message): each shows the pixels the declarations ask for.
// Clears are attachment load ops and reads are copies, so no shader is involved.
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "test_passes.h"

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

constexpr uint32_t kSize = 8;

gpu::Image makeOutput(gpu::Context& ctx) {
    return gpu::Image(ctx, {"out", VK_FORMAT_R8G8B8A8_UNORM, kSize, kSize, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
}

uint32_t corner(gpu::Context& ctx, gpu::Image& out) {
    const auto pixels = gpu::readImage(ctx, out, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    return *pixels.texel<uint32_t>(kSize - 1, kSize - 1);
}

constexpr uint32_t kRed = 0xff0000ffu; // RGBA8 (1, 0, 0, 1) read as a little-endian word

} // namespace

// B1: clearing mip 1 culled the pass that cleared mip 0, so the copy read garbage.
TEST_F(GpuTest, ClearOfOneMipKeepsTheOtherMipOnTheGpu) {
    auto& ctx = context();
    gpu::Image output = makeOutput(ctx);
    RenderGraph g({kSize, kSize});
    auto t = g.createTexture("pyramid", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(kSize, kSize), 2});
    auto out = g.importTexture("out", output, ImportedState::leftForTransferRead());
    g.addPass(
        "mip0", PassKind::Graphics,
        [&](PassBuilder& b) { t = b.colorAttachment(t, ClearValue::rgba(1, 0, 0, 1), 0); },
        [](PassContext&) {});
    g.addPass(
        "mip1", PassKind::Graphics,
        [&](PassBuilder& b) { t = b.colorAttachment(t, ClearValue::rgba(0, 1, 0, 1), 1); },
        [](PassContext&) {});
    out = glint::testing::addCopyOut(g, t, out, "read0");
    GraphExecutor executor(ctx);
    executor.execute(g);
    EXPECT_EQ(corner(ctx, output), kRed);
}

// B2: `read` of v1 ran after W2's clear of v2 (W1 in between was culled).
TEST_F(GpuTest, ReaderOfAnOldVersionRunsBeforeTheNextSurvivingWriter) {
    auto& ctx = context();
    gpu::Image output = makeOutput(ctx);
    RenderGraph g({kSize, kSize});
    auto t = g.createTexture("t", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(kSize, kSize)});
    auto out = g.importTexture("out", output, ImportedState::leftForTransferRead());
    TextureHandle v1, v2;
    g.addPass(
        "P0", PassKind::Graphics,
        [&](PassBuilder& b) { v1 = b.colorAttachment(t, ClearValue::rgba(1, 0, 0, 1)); },
        [](PassContext&) {});
    g.addPass(
        "W1", PassKind::Graphics, [&](PassBuilder& b) { v2 = b.colorAttachment(v1); }, [](PassContext&) {});
    g.addPass(
        "W2", PassKind::Graphics,
        [&](PassBuilder& b) {
            (void)b.colorAttachment(v2, ClearValue::rgba(0, 1, 0, 1));
            b.sideEffect();
        },
        [](PassContext&) {});
    out = glint::testing::addCopyOut(g, v1, out, "read");
    GraphExecutor executor(ctx);
    executor.execute(g);
    EXPECT_EQ(corner(ctx, output), kRed) << "read must see P0's clear, not W2's";
}

// B3: an import arriving with content in SHADER_READ_ONLY_OPTIMAL (default initial stage)
// is sampled by a fragment pass, then by a compute pass. The transition to the read layout
// is a write made for the fragment stage only; without a barrier before the compute read
// synchronization validation reports SYNC-HAZARD-READ-AFTER-WRITE.
TEST_F(GpuTest, ReadAfterATransitionForAnotherStageWaitsForIt) {
    auto& ctx = context();
    gpu::ComputePipeline invert(ctx, glint::testing::testShader("test_invert.comp"));
    gpu::GraphicsPipeline copy(ctx, [] {
        gpu::GraphicsPipelineDesc d;
        d.vertexShader = "fullscreen.vert";
        d.fragmentShader = "test_copy.frag";
        d.fragmentSpirv = glint::testing::testShader("test_copy.frag");
        d.colorFormats = {VK_FORMAT_R8G8B8A8_UNORM};
        return d;
    }());
    gpu::Image source(ctx, {"source", VK_FORMAT_R8G8B8A8_UNORM, kSize, kSize, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    gpu::Image copied(ctx, {"copied", VK_FORMAT_R8G8B8A8_UNORM, kSize, kSize, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    gpu::Image inverted(ctx, {"inverted", VK_FORMAT_R8G8B8A8_UNORM, kSize, kSize, 1, 1,
                              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    GraphExecutor executor(ctx);
    { // Frame 1 leaves `source` red, in SHADER_READ_ONLY_OPTIMAL.
        ImportedState state;
        state.hasContent = false;
        state.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        RenderGraph g({kSize, kSize});
        auto s = g.importTexture("source", source, state);
        g.addPass(
            "fill", PassKind::Graphics,
            [&](PassBuilder& b) { s = b.colorAttachment(s, ClearValue::rgba(1, 0, 0, 1)); },
            [](PassContext&) {});
        executor.execute(g);
    }
    ImportedState readOnly; // content in SHADER_READ_ONLY_OPTIMAL, default (NONE) initial stage
    readOnly.initialLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    RenderGraph g({kSize, kSize});
    auto s = g.importTexture("source", source, readOnly);
    auto c = g.importTexture("copied", copied, ImportedState::leftForTransferRead());
    auto inv = g.importTexture("inverted", inverted, ImportedState::leftForTransferRead());
    g.addPass(
        "fragment", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(s);
            c = b.colorAttachment(c);
        },
        [&, s](PassContext& pc) {
            pc.bindPipeline(copy).bind("source", s).commit();
            vkCmdDraw(pc.cmd(), 3, 1, 0, 0);
        });
    g.addPass(
        "compute", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(s);
            inv = b.writeStorage(inv);
        },
        [&, s, inv](PassContext& pc) {
            pc.bindPipeline(invert).bind("source", s).bind("destination", inv).commit();
            vkCmdDispatch(pc.cmd(), 1, 1, 1);
        });
    executor.execute(g);
    EXPECT_EQ(corner(ctx, copied), kRed);
    EXPECT_EQ(corner(ctx, inverted), 0x00ffff00u) << "1 - red = (0, 1, 1, 0): alpha is inverted too";
}
