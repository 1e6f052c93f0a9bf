// Frames in flight: the host records several frames into command buffers of its own and
// submits them back to back with no host wait in between; synchronization validation must
// stay silent and every frame's results must be right when read back afterwards.
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu/vk_check.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "test_passes.h"

#include <array>
#include <set>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

constexpr uint32_t kW = 40, kH = 24;
constexpr uint32_t kFrames = 3;

void dispatch2d(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}

// The host's side: a command pool, one command buffer per frame and one fence.
struct HostFrames {
    explicit HostFrames(gpu::Context& ctx) : device(ctx.device()) {
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.queueFamilyIndex = ctx.queueFamily();
        gpu::check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = kFrames;
        gpu::check(vkAllocateCommandBuffers(device, &alloc, cmds.data()), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        gpu::check(vkCreateFence(device, &fenceInfo, nullptr, &fence), "vkCreateFence");
    }
    ~HostFrames() {
        vkDestroyFence(device, fence, nullptr);
        vkDestroyCommandPool(device, pool, nullptr);
    }
    VkDevice device;
    VkCommandPool pool = VK_NULL_HANDLE;
    std::array<VkCommandBuffer, kFrames> cmds{};
    VkFence fence = VK_NULL_HANDLE;
};

struct Pipelines : glint::testing::TestPipelines {
    explicit Pipelines(gpu::Context& ctx)
        : TestPipelines(ctx), count(ctx, glint::testing::testShader("test_history.comp")) {}
    gpu::ComputePipeline count;
};

// pattern(seed) -> invert -> invert into the frame's own output; a history counter
// copied out into the frame's own counter image.
RenderGraph buildFrame(gpu::Context&, Pipelines& p, uint32_t seed, gpu::Image& output, gpu::Image& counter) {
    RenderGraph g({kW, kH});
    TextureDesc desc{VK_FORMAT_R8G8B8A8_UNORM};
    auto a = g.createTexture("pattern", desc);
    auto b = g.createTexture("inverted", desc);
    auto out = g.importTexture("output", output, ImportedState::leftForTransferRead());
    a = glint::testing::addPatternPass(g, p.pattern, a, seed);
    b = glint::testing::addInvertPass(g, p.invert, a, b, "invert");
    // The second inversion writes a storage image: the output needs STORAGE usage.
    out = glint::testing::addInvertPass(g, p.invert, b, out, "restore");

    auto history = g.createHistoryTexture("counter", {VK_FORMAT_R32_UINT}, VK_IMAGE_LAYOUT_GENERAL);
    auto counterOut = g.importTexture("counter-out", counter, ImportedState::leftForTransferRead());
    g.addPass(
        "count", PassKind::Compute,
        [&](PassBuilder& pb) {
            pb.readStorage(history.previous);
            history.current = pb.writeStorage(history.current);
        },
        [&p, history](PassContext& pc) {
            pc.bindPipeline(p.count)
                .bind("previous", history.previous)
                .bind("current", history.current)
                .commit();
            dispatch2d(pc.cmd(), pc.extent(history.current));
        });
    glint::testing::addCopyOut(g, history.current, counterOut);
    return g;
}

} // namespace

TEST_F(GpuTest, ThreeFramesRecordedBackToBackWithoutHostWaitAreCleanAndCorrect) {
    auto& ctx = context();
    Pipelines pipelines(ctx);
    HostFrames host(ctx);
    GraphExecutor executor(ctx, kFrames); // one slot per frame in flight
    std::vector<std::unique_ptr<gpu::Image>> outputs, counters;
    const uint32_t seeds[kFrames] = {5, 77, 160};
    for (uint32_t f = 0; f < kFrames; ++f) {
        outputs.push_back(std::make_unique<gpu::Image>(
            ctx, gpu::ImageDesc{"output", VK_FORMAT_R8G8B8A8_UNORM, kW, kH, 1, 1,
                                VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT}));
        counters.push_back(std::make_unique<gpu::Image>(
            ctx, gpu::ImageDesc{"counter-out", VK_FORMAT_R32_UINT, kW, kH, 1, 1,
                                VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT}));
    }
    std::set<VkImage> transientHandles;
    // Record and submit all frames; the only host wait is after the last submission.
    for (uint32_t f = 0; f < kFrames; ++f) {
        RenderGraph g = buildFrame(ctx, pipelines, seeds[f], *outputs[f], *counters[f]);
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        gpu::check(vkBeginCommandBuffer(host.cmds[f], &begin), "vkBeginCommandBuffer");
        executor.record(g, host.cmds[f]);
        // Lavapipe runs submissions one after another, so images shared between frames in
        // flight would still read back right: check that each frame got transients of its own.
        transientHandles.insert(executor.physicalImage(0)->handle());
        gpu::check(vkEndCommandBuffer(host.cmds[f]), "vkEndCommandBuffer");
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = host.cmds[f];
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmdInfo;
        gpu::check(vkQueueSubmit2(ctx.queue(), 1, &submit, f + 1 == kFrames ? host.fence : VK_NULL_HANDLE),
                   "vkQueueSubmit2");
    }
    EXPECT_EQ(executor.frameIndex(), kFrames);
    EXPECT_EQ(transientHandles.size(), kFrames) << "a frame in flight reused another's transient image";
    EXPECT_EQ(executor.allocationCount(), kFrames) << "each frame in flight has transients of its own";
    gpu::check(vkWaitForFences(ctx.device(), 1, &host.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    gpu::check(vkQueueWaitIdle(ctx.queue()), "vkQueueWaitIdle");

    EXPECT_TRUE(executor.collectTimings());
    ASSERT_EQ(executor.timings().size(), 5u);
    for (uint32_t f = 0; f < kFrames; ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        const auto pixels =
            gpu::readImage(ctx, *outputs[f], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(glint::testing::wrongPatternTexels(pixels, seeds[f]), 0u);
        const auto count =
            gpu::readImage(ctx, *counters[f], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        EXPECT_EQ(*count.texel<uint32_t>(0, 0), f + 1) << "history carries across frame slots";
        EXPECT_EQ(*count.texel<uint32_t>(kW - 1, kH - 1), f + 1);
    }
}

TEST_F(GpuTest, ExecutorRejectsZeroFramesInFlight) {
    EXPECT_THROW(GraphExecutor(context(), 0), GraphError);
}
