// Barrier plans compared with golden text (DragonJoker/RenderGraph style): the whole
// plan of a deferred frame with a per-mip pyramid, and of a history resource.
#include "graph/graph_export.h"
#include "graph_fixtures.h"
#include "plan_checker.h"

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::expectMatchesGolden;
using glint::testing::noop;

namespace {

RenderGraph deferredFrame() {
    RenderGraph g({64, 32});
    auto albedo = g.createTexture("albedo", {VK_FORMAT_R8G8B8A8_UNORM});
    auto normal = g.createTexture("normal-mask", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto depth = g.createTexture("depth", {VK_FORMAT_D32_SFLOAT});
    auto hdr = g.createTexture("scene-color", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto hiz = g.createTexture("hiz", {VK_FORMAT_R32_SFLOAT, TextureSize::relative(), kAllMips});
    auto ssr = g.createTexture("ssr", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto out = g.importTexture("output", VK_FORMAT_R8G8B8A8_UNORM, {64, 32}, 1,
                               ImportedState::leftForTransferRead());
    g.addPass(
        "gbuffer", PassKind::Graphics,
        [&](PassBuilder& b) {
            albedo = b.colorAttachment(albedo, ClearValue::rgba(0, 0, 0, 1));
            normal = b.colorAttachment(normal, ClearValue::rgba(0, 0, 0, 0));
            depth = b.depthAttachment(depth, ClearValue::depthValue(1.0f));
        },
        noop);
    g.addPass(
        "lighting", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(albedo);
            b.sample(normal);
            b.sample(depth);
            hdr = b.colorAttachment(hdr);
        },
        noop);
    g.addPass(
        "hiz-mip0", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth);
            hiz = b.writeStorage(hiz, SubresourceRange::mip(0));
        },
        noop);
    for (uint32_t mip = 1; mip < 7; ++mip)
        g.addPass(
            "hiz-mip" + std::to_string(mip), PassKind::Compute,
            [&](PassBuilder& b) {
                b.readStorage(hiz, SubresourceRange::mip(mip - 1));
                hiz = b.writeStorage(hiz, SubresourceRange::mip(mip));
            },
            noop);
    g.addPass(
        "ssr", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(hdr);
            b.sample(depth);
            b.sample(normal);
            b.sample(hiz);
            ssr = b.writeStorage(ssr);
        },
        noop);
    g.addPass(
        "composite", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(ssr);
            out = b.writeStorage(out);
        },
        noop);
    return g;
}

} // namespace

TEST(BarrierPlan, DeferredFrameMatchesGolden) {
    const RenderGraph g = deferredFrame();
    expectMatchesGolden("graph/deferred_frame.txt", planText(g.desc(), compile(g)));
    for (bool aliasing : {true, false}) {
        const auto problems = glint::testing::checkPlan(g.desc(), compile(g, aliasing));
        EXPECT_TRUE(problems.empty()) << problems.front();
    }
}

TEST(BarrierPlan, HistoryResourceMatchesGolden) {
    RenderGraph g({16, 16});
    auto history = g.createHistoryTexture("accum", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto color = g.createTexture("color", {VK_FORMAT_R16G16B16A16_SFLOAT});
    g.addPass(
        "render", PassKind::Graphics, [&](PassBuilder& b) { color = b.colorAttachment(color); }, noop);
    g.addPass(
        "accumulate", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(color);
            b.sample(history.previous);
            history.current = b.writeStorage(history.current);
        },
        noop);
    const auto c = compile(g);
    EXPECT_FALSE(c.resources[history.current.id].aliasable);
    EXPECT_FALSE(c.resources[history.previous.id].aliasable);
    expectMatchesGolden("graph/history.txt", planText(g.desc(), c));
    const auto problems = glint::testing::checkPlan(g.desc(), c);
    EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(BarrierPlan, AttachmentOpsFollowFirstAndLastUse) {
    const RenderGraph g = deferredFrame();
    const auto c = compile(g);
    const PassPlan& gbuffer = c.passes[0];
    ASSERT_EQ(gbuffer.attachments.size(), 3u);
    for (const AttachmentPlan& a : gbuffer.attachments) {
        EXPECT_EQ(a.load, VK_ATTACHMENT_LOAD_OP_CLEAR);
        EXPECT_EQ(a.store, VK_ATTACHMENT_STORE_OP_STORE); // read by lighting / ssr
    }
    const PassPlan& lighting = c.passes[1];
    ASSERT_EQ(lighting.attachments.size(), 1u);
    EXPECT_EQ(lighting.attachments[0].load, VK_ATTACHMENT_LOAD_OP_DONT_CARE); // first use, no clear asked
    EXPECT_EQ(lighting.renderExtent, (Extent{64, 32}));
}

TEST(BarrierPlan, OneBarrierBatchPerPassAndMipsMerged) {
    const RenderGraph g = deferredFrame();
    const auto c = compile(g);
    const PassPlan& ssr = c.passes[c.orderOf(9)];
    // The whole pyramid goes GENERAL -> READ_ONLY for the tracer: one merged range per
    // identical transition, never one barrier per mip when they match.
    std::size_t hizBarriers = 0;
    for (const ImageBarrier& b : ssr.barriers.images)
        hizBarriers += g.desc().resources[b.resource].name == "hiz";
    EXPECT_LE(hizBarriers, 2u);
}

// SSR tile classification's shape: dispatch arguments reset by a transfer, counted up by a
// compute pass's atomics, then read by vkCmdDispatchIndirect of the next compute pass. The
// indirect read happens at DRAW_INDIRECT (not COMPUTE_SHADER): the barrier must name that
// stage and INDIRECT_COMMAND_READ, and the buffer must be created with INDIRECT_BUFFER usage.
TEST(BarrierPlan, IndirectDispatchArgumentsWaitForTheComputeWrite) {
    RenderGraph g({64, 32});
    auto arguments = g.createBuffer("arguments", {12});
    auto tiles = g.createBuffer("tiles", {64});
    auto out = g.createTexture("out", {VK_FORMAT_R16G16B16A16_SFLOAT});
    g.addPass(
        "reset", PassKind::Transfer,
        [&](PassBuilder& b) { arguments = b.write(arguments, Access::TransferDst); }, noop);
    g.addPass(
        "classify", PassKind::Compute,
        [&](PassBuilder& b) {
            arguments = b.write(arguments, Access::StorageReadWrite);
            tiles = b.write(tiles, Access::StorageWrite);
        },
        noop);
    g.addPass(
        "trace", PassKind::Compute,
        [&](PassBuilder& b) {
            b.read(arguments, Access::IndirectRead);
            b.read(tiles, Access::StorageRead);
            out = b.writeStorage(out);
        },
        noop);
    g.markOutput(out);
    const auto c = compile(g);
    ASSERT_EQ(c.passes.size(), 3u);
    const auto barrierFor = [&](const PassPlan& p, const char* name) -> const BufferBarrier* {
        for (const BufferBarrier& b : p.barriers.buffers)
            if (g.desc().resources[b.resource].name == name)
                return &b;
        return nullptr;
    };
    const PassPlan& classify = c.passes[c.orderOf(1)];
    const BufferBarrier* afterReset = barrierFor(classify, "arguments");
    ASSERT_NE(afterReset, nullptr);
    EXPECT_EQ(afterReset->srcStage, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
    EXPECT_EQ(afterReset->srcAccess, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    EXPECT_EQ(afterReset->dstStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    const PassPlan& trace = c.passes[c.orderOf(2)];
    const BufferBarrier* indirect = barrierFor(trace, "arguments");
    ASSERT_NE(indirect, nullptr);
    EXPECT_EQ(indirect->srcStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(indirect->srcAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(indirect->dstStage, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT);
    EXPECT_EQ(indirect->dstAccess, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    const BufferBarrier* list = barrierFor(trace, "tiles");
    ASSERT_NE(list, nullptr);
    EXPECT_EQ(list->dstStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(list->dstAccess, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    const VkBufferUsageFlags usage = c.resources[arguments.id].bufferUsage;
    EXPECT_TRUE(usage & VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    EXPECT_TRUE(usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    EXPECT_TRUE(usage & VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    const auto problems = glint::testing::checkPlan(g.desc(), c);
    EXPECT_TRUE(problems.empty()) << problems.front();
}
