// Small graphs run on lavapipe with synchronization validation: exact pixels, zero
// validation messages (the GpuTest guard), aliasing on and off, per-mip barriers,
// history across frames, resource reuse and per-pass timing.
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "test_passes.h"

#include <algorithm>
#include <cmath>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

constexpr uint32_t kW = 48, kH = 40;

void dispatch2d(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}

struct Pipelines : glint::testing::TestPipelines {
    explicit Pipelines(gpu::Context& ctx)
        : TestPipelines(ctx), copy(ctx, [] {
              gpu::GraphicsPipelineDesc d;
              d.vertexShader = "fullscreen.vert";
              d.fragmentShader = "test_copy.frag";
              d.fragmentSpirv = glint::testing::testShader("test_copy.frag");
              d.colorFormats = {VK_FORMAT_R8G8B8A8_UNORM};
              return d;
          }()) {}
    gpu::GraphicsPipeline copy;
};

// pattern -> invert -> invert -> copy (graphics) -> imported output. The first and
// third textures never live at the same time, so with aliasing they share memory.
const CompiledGraph& runChain(gpu::Context&, GraphExecutor& executor, Pipelines& p, gpu::Image& output,
                              bool aliasing) {
    RenderGraph g({kW, kH});
    TextureDesc desc{VK_FORMAT_R8G8B8A8_UNORM};
    auto a = g.createTexture("pattern", desc);
    auto b = g.createTexture("inverted", desc);
    auto c = g.createTexture("restored", desc);
    auto out = g.importTexture("output", output, ImportedState::leftForTransferRead());
    a = glint::testing::addPatternPass(g, p.pattern, a, 5);
    b = glint::testing::addInvertPass(g, p.invert, a, b, "invert");
    c = glint::testing::addInvertPass(g, p.invert, b, c, "restore");
    g.addPass(
        "copy", PassKind::Graphics,
        [&](PassBuilder& pb) {
            pb.sample(c);
            out = pb.colorAttachment(out);
        },
        [&, c](PassContext& pc) {
            pc.bindPipeline(p.copy).bind("source", c).commit();
            vkCmdDraw(pc.cmd(), 3, 1, 0, 0);
        });
    ExecuteOptions options;
    options.aliasing = aliasing;
    return executor.execute(g, options);
}

} // namespace

TEST_F(GpuTest, GraphComputeThenGraphicsGivesExactPixelsWithAndWithoutAliasing) {
    auto& ctx = context();
    Pipelines pipelines(ctx);
    for (bool aliasing : {true, false}) {
        SCOPED_TRACE(aliasing ? "aliasing on" : "aliasing off");
        gpu::Image output(ctx, {"output", VK_FORMAT_R8G8B8A8_UNORM, kW, kH, 1, 1,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
        GraphExecutor executor(ctx);
        const CompiledGraph& plan = runChain(ctx, executor, pipelines, output, aliasing);
        if (aliasing) {
            EXPECT_LT(plan.memory.bytesWithAliasing, plan.memory.bytesWithoutAliasing);
        } else {
            EXPECT_EQ(plan.memory.bytesWithAliasing, plan.memory.bytesWithoutAliasing);
        }
        const auto pixels =
            gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(glint::testing::wrongPatternTexels(pixels), 0u);
    }
}

TEST_F(GpuTest, GraphReusesResourcesAndTimesEveryPassInOrder) {
    auto& ctx = context();
    Pipelines pipelines(ctx);
    gpu::Image output(ctx, {"output", VK_FORMAT_R8G8B8A8_UNORM, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    GraphExecutor executor(ctx);
    for (int frame = 0; frame < 3; ++frame) {
        runChain(ctx, executor, pipelines, output, true);
        // Frames after the first declare the same graph: the plan is reused, not compiled.
        EXPECT_EQ(executor.planReused(), frame > 0) << "frame " << frame;
    }
    EXPECT_EQ(executor.compiledPlanCount(), 1u);
    EXPECT_EQ(executor.reusedPlanCount(), 2u);
    EXPECT_EQ(executor.allocationCount(), 1u) << "an unchanged plan must not reallocate";
    const auto& timings = executor.timings();
    ASSERT_EQ(timings.size(), 4u);
    const char* names[] = {"pattern", "invert", "restore", "copy"};
    for (std::size_t i = 0; i < timings.size(); ++i) {
        EXPECT_EQ(timings[i].name, names[i]);
        EXPECT_LE(timings[i].beginTicks, timings[i].endTicks);
        if (i > 0) {
            EXPECT_LE(timings[i - 1].endTicks, timings[i].beginTicks);
        }
    }
    auto pixels = gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                 VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    EXPECT_EQ(glint::testing::wrongPatternTexels(pixels), 0u);
    // Other options, other key: compiled again (and still right).
    runChain(ctx, executor, pipelines, output, false);
    EXPECT_FALSE(executor.planReused());
    EXPECT_EQ(executor.compiledPlanCount(), 2u);
    pixels = gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    EXPECT_EQ(glint::testing::wrongPatternTexels(pixels), 0u);
}

TEST_F(GpuTest, GraphPlacesBarriersBetweenMipLevels) {
    auto& ctx = context();
    constexpr uint32_t size = 32, mips = 6;
    gpu::Image pyramid(ctx, {"pyramid", VK_FORMAT_R32_SFLOAT, size, size, mips, 1,
                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    gpu::ComputePipeline fill(ctx, glint::testing::testShader("test_fill_r32f.comp"));
    gpu::ComputePipeline reduce(ctx, glint::testing::testShader("test_min_reduce.comp"));
    ImportedState state;
    state.hasContent = false;
    state.finalLayout = VK_IMAGE_LAYOUT_GENERAL;
    state.finalStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    state.finalAccess = VK_ACCESS_2_MEMORY_READ_BIT;
    RenderGraph g({size, size});
    auto h = g.importTexture("pyramid", pyramid, state);
    g.addPass(
        "mip0", PassKind::Compute, [&](PassBuilder& b) { h = b.writeStorage(h, SubresourceRange::mip(0)); },
        [&, h](PassContext& pc) {
            pc.bindPipeline(fill).bindMip("destination", h, 0).commit();
            dispatch2d(pc.cmd(), pc.extent(h, 0));
        });
    for (uint32_t mip = 1; mip < mips; ++mip)
        g.addPass(
            "mip" + std::to_string(mip), PassKind::Compute,
            [&](PassBuilder& b) {
                b.readStorage(h, SubresourceRange::mip(mip - 1));
                h = b.writeStorage(h, SubresourceRange::mip(mip));
            },
            [&, h, mip](PassContext& pc) {
                pc.bindPipeline(reduce).bindMip("source", h, mip - 1).bindMip("destination", h, mip).commit();
                dispatch2d(pc.cmd(), pc.extent(h, mip));
            });
    GraphExecutor executor(ctx);
    executor.execute(g);

    std::vector<float> expected(size * size);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            expected[y * size + x] = float((x * 37 + y * 91) % 101) / 101.0f;
    for (uint32_t mip = 0, w = size; mip < mips; ++mip, w /= 2) {
        const auto level =
            gpu::readImage(ctx, pyramid, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_MEMORY_READ_BIT, mip);
        std::size_t wrong = 0;
        for (uint32_t y = 0; y < w; ++y)
            for (uint32_t x = 0; x < w; ++x)
                wrong += *level.texel<float>(x, y) != expected[y * w + x];
        EXPECT_EQ(wrong, 0u) << "mip " << mip;
        std::vector<float> next((w / 2) * (w / 2));
        for (uint32_t y = 0; y < w / 2; ++y)
            for (uint32_t x = 0; x < w / 2; ++x)
                next[y * (w / 2) + x] =
                    std::min({expected[2 * y * w + 2 * x], expected[2 * y * w + 2 * x + 1],
                              expected[(2 * y + 1) * w + 2 * x], expected[(2 * y + 1) * w + 2 * x + 1]});
        expected = next;
    }
}

TEST_F(GpuTest, HistoryTextureCarriesLastFramesValue) {
    auto& ctx = context();
    gpu::ComputePipeline step(ctx, glint::testing::testShader("test_history.comp"));
    GraphExecutor executor(ctx);
    gpu::Image output(ctx, {"counter-out", VK_FORMAT_R32_UINT, 16, 8, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    for (uint32_t frame = 1; frame <= 3; ++frame) {
        RenderGraph g({16, 8});
        auto history = g.createHistoryTexture("counter", {VK_FORMAT_R32_UINT}, VK_IMAGE_LAYOUT_GENERAL);
        g.addPass(
            "count", PassKind::Compute,
            [&](PassBuilder& b) {
                b.readStorage(history.previous);
                history.current = b.writeStorage(history.current);
            },
            [&, history](PassContext& pc) {
                pc.bindPipeline(step)
                    .bind("previous", history.previous)
                    .bind("current", history.current)
                    .commit();
                dispatch2d(pc.cmd(), pc.extent(history.current));
            });
        // Read the history back through the graph: a transfer pass copies it out.
        auto out = g.importTexture("counter-out", output, ImportedState::leftForTransferRead());
        out = glint::testing::addCopyOut(g, history.current, out);
        executor.execute(g);
        const auto value =
            gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(*value.texel<uint32_t>(0, 0), frame);
        EXPECT_EQ(*value.texel<uint32_t>(15, 7), frame);
    }
}

// Issue #17 B5: a history keeps last frame's value when a frame changes how it accesses
// `current` (adds a copy: new usage flags) or does not touch the history at all. Before
// the fix both images were recreated and zeroed, so the counter restarted at 1.
TEST_F(GpuTest, HistorySurvivesChangedAccessesAndUntouchedFrames) {
    auto& ctx = context();
    gpu::ComputePipeline step(ctx, glint::testing::testShader("test_history.comp"));
    GraphExecutor executor(ctx);
    gpu::Image output(ctx, {"counter-out", VK_FORMAT_R32_UINT, 16, 8, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    struct Frame {
        bool count;
        bool exportValue;
        uint32_t expected;
    };
    // Frame 1 counts without a copy; frame 2 adds the copy; frame 3 leaves the history alone.
    const Frame frames[] = {{true, false, 0}, {true, true, 2}, {false, false, 0}, {true, true, 3}};
    for (const Frame& f : frames) {
        RenderGraph g({16, 8});
        auto history = g.createHistoryTexture("counter", {VK_FORMAT_R32_UINT}, VK_IMAGE_LAYOUT_GENERAL);
        auto out = g.importTexture("counter-out", output, ImportedState::leftForTransferRead());
        if (f.count)
            g.addPass(
                "count", PassKind::Compute,
                [&](PassBuilder& b) {
                    b.readStorage(history.previous);
                    history.current = b.writeStorage(history.current);
                },
                [&, history](PassContext& pc) {
                    pc.bindPipeline(step)
                        .bind("previous", history.previous)
                        .bind("current", history.current)
                        .commit();
                    dispatch2d(pc.cmd(), pc.extent(history.current));
                });
        if (f.exportValue)
            out = glint::testing::addCopyOut(g, history.current, out);
        executor.execute(g);
        if (!f.exportValue)
            continue;
        const auto value =
            gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(*value.texel<uint32_t>(0, 0), f.expected);
        EXPECT_EQ(*value.texel<uint32_t>(15, 7), f.expected);
    }
}
