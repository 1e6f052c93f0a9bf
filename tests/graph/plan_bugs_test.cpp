// Regression tests for issue #17's plan bugs (B1-B4) and the minor validation gaps, and
// for issue #15's quadratic fan-out. Each case is the reproducer, as plain data.
#include "graph/detail/compile_phases.h"
#include "graph_fixtures.h"
#include "plan_checker.h"

#include <algorithm>

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::compileError;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

TextureDesc twoMips() {
    return {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(8, 8), 2, 1};
}

ImportedState readOnlyWithContent() {
    ImportedState s;
    s.initialLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    return s;
}

const AttachmentPlan& attachmentOf(const CompiledGraph& c, PassId pass) {
    return c.passes[c.orderOf(pass)].attachments.at(0);
}

} // namespace

// B1: clearing mip 1 must not hide the producer of mip 0 from a later reader of mip 0.
TEST(PlanBugs, ClearOfOneMipKeepsTheOtherMipsProducer) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("pyramid", twoMips());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    const PassId mip0 = g.addPass(
        "mip0", PassKind::Graphics, [&](PassBuilder& b) { t = b.colorAttachment(t, ClearValue{}, 0); }, noop);
    g.addPass(
        "mip1", PassKind::Graphics, [&](PassBuilder& b) { t = b.colorAttachment(t, ClearValue{}, 1); }, noop);
    g.addPass(
        "read0", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t, SubresourceRange::mip(0));
            out = b.writeStorage(out);
        },
        noop);
    const CompiledGraph c = compile(g);
    ASSERT_FALSE(c.culled[mip0]) << "read0 reads mip 0, which only 'mip0' wrote";
    EXPECT_TRUE(glint::testing::checkPlan(g.desc(), c).empty());
    EXPECT_EQ(attachmentOf(c, mip0).store, VK_ATTACHMENT_STORE_OP_STORE);
}

// B1, second half: a reader two versions later still needs the store.
TEST(PlanBugs, StoreOpFollowsAnyLaterReaderOfTheMip) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("pyramid", twoMips());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    const PassId mip0 = g.addPass(
        "mip0", PassKind::Graphics,
        [&](PassBuilder& b) {
            t = b.colorAttachment(t, ClearValue{}, 0);
            b.sideEffect();
        },
        noop);
    g.addPass(
        "mip1", PassKind::Graphics,
        [&](PassBuilder& b) {
            t = b.colorAttachment(t, ClearValue{}, 1);
            b.sideEffect();
        },
        noop);
    g.addPass(
        "read0", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t, SubresourceRange::mip(0));
            out = b.writeStorage(out);
        },
        noop);
    EXPECT_EQ(attachmentOf(compile(g), mip0).store, VK_ATTACHMENT_STORE_OP_STORE);
}

// B2: a reader of v1 declared after W2 must still run before W2, although the writer in
// between (W1) is culled.
TEST(PlanBugs, WriteAfterReadThroughACulledWriter) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    TextureHandle v1, v2;
    g.addPass(
        "P0", PassKind::Graphics, [&](PassBuilder& b) { v1 = b.colorAttachment(t, ClearValue{}); }, noop);
    const PassId w1 = g.addPass(
        "W1", PassKind::Graphics, [&](PassBuilder& b) { v2 = b.colorAttachment(v1); }, noop);
    const PassId w2 = g.addPass(
        "W2", PassKind::Graphics,
        [&](PassBuilder& b) {
            (void)b.colorAttachment(v2, ClearValue{});
            b.sideEffect();
        },
        noop);
    const PassId read = g.addPass(
        "read", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(v1);
            out = b.writeStorage(out);
        },
        noop);
    const CompiledGraph c = compile(g);
    ASSERT_TRUE(c.culled[w1]);
    EXPECT_LT(c.orderOf(read), c.orderOf(w2)) << "read would see W2's clear instead of P0's";
    EXPECT_TRUE(glint::testing::checkPlan(g.desc(), c).empty());
}

// B3: the transition to the read layout is a write; a read at another stage waits for it.
TEST(PlanBugs, ReadAfterTransitionAtAnotherStageGetsABarrier) {
    RenderGraph g({8, 8});
    auto img = g.importTexture("img", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, readOnlyWithContent());
    auto a = g.createTexture("a", rgba8());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    g.addPass(
        "fragment", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(img);
            a = b.colorAttachment(a, ClearValue{});
        },
        noop);
    const PassId compute = g.addPass(
        "compute", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(img);
            b.sample(a);
            out = b.writeStorage(out);
        },
        noop);
    const CompiledGraph c = compile(g);
    bool waits = false;
    for (const ImageBarrier& b : c.passes[c.orderOf(compute)].barriers.images)
        waits |= b.resource == img.id && (b.srcStage & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT) &&
                 (b.dstStage & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_TRUE(waits) << "the compute read races with the fragment-stage layout transition";
    EXPECT_TRUE(glint::testing::checkPlan(g.desc(), c).empty());
}

// B3 with a history whose history layout differs from the read layout.
TEST(PlanBugs, HistoryReadAfterTransitionAtAnotherStageGetsABarrier) {
    RenderGraph g({8, 8});
    auto h = g.createHistoryTexture("h", rgba8(), VK_IMAGE_LAYOUT_GENERAL);
    auto a = g.createTexture("a", rgba8());
    g.addPass(
        "fragment", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(h.previous);
            a = b.colorAttachment(a, ClearValue{});
        },
        noop);
    const PassId compute = g.addPass(
        "compute", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(h.previous);
            b.sample(a);
            h.current = b.writeStorage(h.current);
        },
        noop);
    const CompiledGraph c = compile(g);
    bool waits = false;
    for (const ImageBarrier& b : c.passes[c.orderOf(compute)].barriers.images)
        waits |= b.resource == h.previous.id && (b.srcStage & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    EXPECT_TRUE(waits);
}

// B4: old handles make real cycles through the normal API; the message names one.
TEST(PlanBugs, CycleMessageNamesPassesOnTheCycle) {
    RenderGraph g({8, 8});
    auto e = g.importTexture("E", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, readOnlyWithContent());
    auto d = g.importTexture("D", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, readOnlyWithContent());
    auto cTex = g.createTexture("C", rgba8());
    const TextureHandle oldE = e, oldD = d;
    g.addPass(
        "p0", PassKind::Compute, [&](PassBuilder& b) { e = b.writeStorage(e); }, noop);
    g.addPass(
        "p1", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(oldE);
            cTex = b.writeStorage(cTex);
            d = b.writeStorage(d);
        },
        noop);
    g.addPass(
        "p2", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(cTex);
            b.sample(oldD);
            b.sideEffect();
        },
        noop);
    const std::string error = compileError(g.desc());
    EXPECT_NE(error.find("cycle detected: 'p1' -> 'p2' -> 'p1'"), std::string::npos) << error;
}

TEST(PlanValidation, OutputThatNothingWritesIsAnError) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("never-written", rgba8());
    g.markOutput(t);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("'never-written' is marked as an output, but no pass writes it"), std::string::npos)
        << e;
}

TEST(PlanValidation, DefaultImportedStateOnATextureIsAnError) {
    RenderGraph g({8, 8});
    auto img = g.importTexture("img", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState{});
    g.addPass(
        "use", PassKind::Compute, [&](PassBuilder& b) { img = b.writeStorage(img); }, noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("'img': imported with content in layout UNDEFINED"), std::string::npos) << e;
}

TEST(PlanValidation, PassReadingItsOwnOutputIsAnError) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    g.addPass(
        "loop", PassKind::Compute,
        [&](PassBuilder& b) {
            b.readStorage(b.writeStorage(t));
            b.sideEffect();
        },
        noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("pass 'loop' reads its own output"), std::string::npos) << e;
    EXPECT_NE(e.find("'t'"), std::string::npos) << e;
}

TEST(PlanValidation, ImportUsageMustCoverItsAccesses) {
    RenderGraph g({8, 8});
    auto img = g.importTexture("sampled-only", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1,
                               ImportedState::leftForTransferRead());
    g.addPass(
        "write", PassKind::Compute, [&](PassBuilder& b) { img = b.writeStorage(img); }, noop);
    GraphDesc d = g.desc();
    d.resources[img.id].importedImageUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    const std::string e = compileError(d);
    EXPECT_NE(e.find("pass 'write' storage-write of resource 'sampled-only'"), std::string::npos) << e;
    d.resources[img.id].importedImageUsage |= VK_IMAGE_USAGE_STORAGE_BIT;
    EXPECT_EQ(compileError(d), "(no error)");
}

TEST(PlanValidation, DuplicatePassNamesAreAnError) {
    RenderGraph g({8, 8});
    for (int i = 0; i < 2; ++i) {
        auto t = g.createTexture("t" + std::to_string(i), rgba8());
        g.addPass(
            "same", PassKind::Compute,
            [&](PassBuilder& b) {
                (void)b.writeStorage(t);
                b.sideEffect();
            },
            noop);
    }
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("two passes are named 'same'"), std::string::npos) << e;
}

TEST(PlanValidation, DuplicateHistoryNamesAreAnError) {
    RenderGraph g({8, 8});
    auto a = g.createHistoryTexture("taa", rgba8());
    auto b = g.createHistoryTexture("taa", {VK_FORMAT_R16G16B16A16_SFLOAT});
    g.addPass(
        "write", PassKind::Compute,
        [&](PassBuilder& p) {
            a.current = p.writeStorage(a.current);
            b.current = p.writeStorage(b.current);
        },
        noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("two history textures are named 'taa'"), std::string::npos) << e;
}

// Issue #15: one producer with 100,000 readers. The work is bounded structurally: the
// dependency graph has one edge per reader (not one per reader pair), and each version
// lists each reader once.
TEST(PlanScale, FanOutIsLinearInEdges) {
    constexpr uint32_t kReaders = 100000;
    GraphDesc d;
    d.outputExtent = {8, 8};
    d.resources.push_back({.name = "shared"});
    d.passes.push_back({"producer", PassKind::Compute, {{0, 0, Access::StorageWrite}}});
    for (uint32_t i = 0; i < kReaders; ++i)
        d.passes.push_back(
            {"reader" + std::to_string(i), PassKind::Compute, {{0, 1, Access::SampledRead}}, true});
    // Plus one later writer: every reader gets a write-after-read edge to it.
    d.passes.push_back({"overwrite", PassKind::Compute, {{0, 1, Access::StorageWrite}}, true});
    detail::Workspace ws;
    detail::validate(d, ws);
    const auto needsVersion1 =
        std::count_if(ws.index.accesses.begin(), ws.index.accesses.end(), [](const auto& a) {
            return a.resource == 0 && a.version == 1 && (a.flags & detail::kAccessNeedsContent);
        });
    EXPECT_EQ(needsVersion1, kReaders + 1); // the overwriter keeps content too
    detail::EdgeLists edges;                // validate() builds none here: every edge goes forward
    detail::dependencyEdges(d, ws.index, ws, edges);
    EXPECT_LE(detail::edgeCount(edges), 2u * kReaders + 4u);
    const CompiledGraph c = glint::graph::compileGraph(d, {}, glint::testing::fakeRequirements);
    EXPECT_EQ(c.passes.size(), kReaders + 2);
    EXPECT_EQ(c.passes.front().pass, 0u);
    EXPECT_EQ(c.passes.back().pass, kReaders + 1);
}
