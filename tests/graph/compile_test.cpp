// Ordering, culling and validation of the graph compiler, without a GPU.
#include "graph/graph_export.h"
#include "graph/render_graph.h"
#include "graph_fixtures.h"

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::compileError;
using glint::testing::depth32;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

struct Handles {
    TextureHandle out;
};

std::vector<std::string> orderNames(const RenderGraph& g, const CompiledGraph& c) {
    std::vector<std::string> names;
    for (const PassPlan& p : c.passes)
        names.push_back(g.desc().passes[p.pass].name);
    return names;
}

} // namespace

TEST(GraphOrder, ProducersRunBeforeConsumersWhateverTheDeclarationOrder) {
    // Declared consumer-first by hand: the desc is plain data, so forge it directly.
    GraphDesc d;
    d.outputExtent = {64, 64};
    d.resources.push_back({.name = "a"});
    d.resources.push_back({.name = "out", .imported = true});
    d.resources[1].importedExtent = {64, 64};
    d.resources[1].importedState = ImportedState::leftForTransferRead();
    d.passes.push_back(
        {"consume", PassKind::Compute, {{0, 1, Access::SampledRead}, {1, 0, Access::StorageWrite}}});
    d.passes.push_back({"produce", PassKind::Compute, {{0, 0, Access::StorageWrite}}});
    const CompiledGraph c = glint::graph::compileGraph(d, {}, glint::testing::fakeRequirements);
    ASSERT_EQ(c.passes.size(), 2u);
    EXPECT_EQ(c.passes[0].pass, 1u);
    EXPECT_EQ(c.passes[1].pass, 0u);
}

TEST(GraphOrder, IndependentPassesKeepDeclarationOrderAndResultIsDeterministic) {
    RenderGraph g({32, 32});
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {32, 32}, 1, ImportedState::leftForTransferRead());
    std::vector<TextureHandle> parts;
    for (int i = 0; i < 4; ++i) {
        auto t = g.createTexture("t" + std::to_string(i), rgba8());
        g.addPass(
            "make" + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& b) { parts.push_back(b.writeStorage(t)); }, noop);
    }
    g.addPass(
        "combine", PassKind::Compute,
        [&](PassBuilder& b) {
            for (auto& p : parts)
                b.sample(p);
            out = b.writeStorage(out);
        },
        noop);
    const auto first = compile(g);
    EXPECT_EQ(orderNames(g, first),
              (std::vector<std::string>{"make0", "make1", "make2", "make3", "combine"}));
    const auto second = compile(g);
    EXPECT_EQ(glint::graph::planText(g.desc(), first), glint::graph::planText(g.desc(), second));
}

TEST(GraphOrder, WriteAfterReadWaitsForTheReaders) {
    RenderGraph g({16, 16});
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, 1, ImportedState::leftForTransferRead());
    auto t = g.createTexture("t", rgba8());
    TextureHandle v1, v2;
    g.addPass(
        "write1", PassKind::Compute, [&](PassBuilder& b) { v1 = b.writeStorage(t); }, noop);
    // Declared before the reader, but it overwrites what the reader needs: it must wait.
    g.addPass(
        "reader", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(v1);
            out = b.writeStorage(out);
        },
        noop);
    g.addPass(
        "write2", PassKind::Compute, [&](PassBuilder& b) { v2 = b.writeStorage(v1); }, noop);
    g.addPass(
        "reader2", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(v2);
            b.sideEffect();
        },
        noop);
    const auto c = compile(g);
    EXPECT_EQ(orderNames(g, c), (std::vector<std::string>{"write1", "reader", "write2", "reader2"}));
}

TEST(GraphCull, UnusedPassesAreCulledAndSideEffectsAndOutputsSurvive) {
    RenderGraph g({16, 16});
    auto a = g.createTexture("a", rgba8());
    auto unused = g.createTexture("unused", rgba8());
    auto kept = g.createTexture("kept", rgba8());
    TextureHandle a1, kept1;
    g.addPass(
        "makeA", PassKind::Compute, [&](PassBuilder& b) { a1 = b.writeStorage(a); }, noop);
    g.addPass(
        "dead", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(a1);
            (void)b.writeStorage(unused);
        },
        noop);
    g.addPass(
        "effect", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(a1);
            b.sideEffect();
        },
        noop);
    g.addPass(
        "output", PassKind::Compute, [&](PassBuilder& b) { kept1 = b.writeStorage(kept); }, noop);
    g.markOutput(kept1);
    const auto c = compile(g);
    EXPECT_EQ(orderNames(g, c), (std::vector<std::string>{"makeA", "effect", "output"}));
    EXPECT_TRUE(c.culled[1]);
    EXPECT_FALSE(c.resources[unused.id].used);
}

TEST(GraphCull, PassesWritingImportedResourcesAreNeverCulled) {
    RenderGraph g({8, 8});
    auto out =
        g.importTexture("swap", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    g.addPass(
        "blit", PassKind::Compute, [&](PassBuilder& b) { out = b.writeStorage(out); }, noop);
    EXPECT_FALSE(compile(g).culled[0]);
}

// skaarj1989/FrameGraph freed the inputs of a side-effect-only pass too early. Here the
// side-effect pass runs last and reads A, so A must live until then, and a texture
// created for a pass in between must not take A's memory.
TEST(GraphCull, InputsOfSideEffectOnlyPassStayAliveUntilItRuns) {
    RenderGraph g({64, 64});
    auto a = g.createTexture("A", rgba8());
    auto b = g.createTexture("B", rgba8());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}, 1, ImportedState::leftForTransferRead());
    TextureHandle a1, b1;
    g.addPass(
        "writeA", PassKind::Compute, [&](PassBuilder& p) { a1 = p.writeStorage(a); }, noop);
    g.addPass(
        "writeB", PassKind::Compute, [&](PassBuilder& p) { b1 = p.writeStorage(b); }, noop);
    g.addPass(
        "useB", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(b1);
            out = p.writeStorage(out);
        },
        noop);
    g.addPass(
        "readbackA", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a1);
            p.sideEffect();
        },
        noop);
    const auto c = compile(g);
    ASSERT_EQ(c.passes.size(), 4u);
    const ResourcePlan& pa = c.resources[a.id];
    const ResourcePlan& pb = c.resources[b.id];
    EXPECT_EQ(pa.lastUse, c.orderOf(3));
    const bool shareMemory = pa.memoryBlock == pb.memoryBlock &&
                             pa.memoryOffset < pb.memoryOffset + pb.memorySize &&
                             pb.memoryOffset < pa.memoryOffset + pa.memorySize;
    EXPECT_FALSE(shareMemory) << "A is still needed by the side-effect pass while B is alive";
}

TEST(GraphValidation, CycleIsReportedWithItsPasses) {
    GraphDesc d;
    d.outputExtent = {8, 8};
    d.resources.push_back({.name = "x"});
    d.resources.push_back({.name = "y"});
    d.passes.push_back(
        {"alpha", PassKind::Compute, {{0, 1, Access::SampledRead}, {1, 0, Access::StorageWrite}}});
    d.passes.push_back(
        {"beta", PassKind::Compute, {{1, 1, Access::SampledRead}, {0, 0, Access::StorageWrite}}, true});
    const std::string e = compileError(d);
    EXPECT_NE(e.find("cycle detected: 'alpha' -> 'beta' -> 'alpha'"), std::string::npos) << e;
}

TEST(GraphValidation, ReadOfResourceNobodyWritesNamesPassAndResource) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("orphan", rgba8());
    g.addPass(
        "lonely", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t);
            b.sideEffect();
        },
        noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("pass 'lonely' reads resource 'orphan', but no pass writes it"), std::string::npos) << e;
}

TEST(GraphValidation, TwoWritesOfOneVersionAreRejected) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("shared", rgba8());
    g.addPass(
        "first", PassKind::Compute, [&](PassBuilder& b) { (void)b.writeStorage(t); }, noop);
    g.addPass(
        "second", PassKind::Compute, [&](PassBuilder& b) { (void)b.writeStorage(t); }, noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("resource 'shared': version 0 is written by both pass 'first' and pass 'second'"),
              std::string::npos)
        << e;
}

TEST(GraphValidation, StorageWriteToDepthFormatIsRejected) {
    RenderGraph g({8, 8});
    auto d = g.createTexture("depth", depth32());
    g.addPass(
        "bad", PassKind::Compute, [&](PassBuilder& b) { (void)b.writeStorage(d); }, noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(
        e.find("pass 'bad' storage-write of resource 'depth': storage access to depth format D32_SFLOAT"),
        std::string::npos)
        << e;
}

TEST(GraphValidation, ColorAttachmentWithDepthFormatAndDepthWithColorAreRejected) {
    RenderGraph g({8, 8});
    auto d = g.createTexture("depth", depth32());
    g.addPass(
        "bad", PassKind::Graphics, [&](PassBuilder& b) { (void)b.colorAttachment(d); }, noop);
    EXPECT_NE(compileError(g.desc()).find("color attachment with depth format"), std::string::npos);
    RenderGraph g2({8, 8});
    auto c = g2.createTexture("color", rgba8());
    g2.addPass(
        "bad2", PassKind::Graphics, [&](PassBuilder& b) { (void)b.depthAttachment(c); }, noop);
    EXPECT_NE(compileError(g2.desc()).find("depth attachment with color format R8G8B8A8_UNORM"),
              std::string::npos);
}

TEST(GraphValidation, AttachmentSizeMismatchNamesBothResources) {
    RenderGraph g({64, 32});
    auto full = g.createTexture("full", rgba8());
    auto half = g.createTexture("half", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(0.5f, 0.5f), 1, 1});
    g.addPass(
        "mrt", PassKind::Graphics,
        [&](PassBuilder& b) {
            (void)b.colorAttachment(full);
            (void)b.colorAttachment(half);
        },
        noop);
    const std::string e = compileError(g.desc());
    EXPECT_NE(e.find("pass 'mrt': attachment resource 'half' is 32x16 but resource 'full' is 64x32"),
              std::string::npos)
        << e;
}

TEST(GraphValidation, AttachmentInComputePassAndConflictingLayoutsAreRejected) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    g.addPass(
        "compute", PassKind::Compute, [&](PassBuilder& b) { (void)b.colorAttachment(t); }, noop);
    EXPECT_NE(compileError(g.desc()).find("attachments need a graphics pass"), std::string::npos);

    RenderGraph g2({8, 8});
    auto u = g2.createTexture("u", rgba8());
    TextureHandle u1;
    g2.addPass(
        "make", PassKind::Compute, [&](PassBuilder& b) { u1 = b.writeStorage(u); }, noop);
    g2.addPass(
        "both", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(u1);
            b.readStorage(u1);
            b.sideEffect();
        },
        noop);
    const std::string e = compileError(g2.desc());
    EXPECT_NE(e.find("pass 'both' uses mip 0 of resource 'u' as both sampled-read and storage-read"),
              std::string::npos)
        << e;
}

TEST(GraphValidation, MipRangeBeyondTheTextureIsRejected) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("pyramid", {VK_FORMAT_R32_SFLOAT, TextureSize::relative(), kAllMips, 1});
    // Rejected where it is declared (issue 15), naming the pass and the resource.
    std::string e = "(no error)";
    try {
        g.addPass(
            "deep", PassKind::Compute,
            [&](PassBuilder& b) { (void)b.writeStorage(t, SubresourceRange::mip(4)); }, noop);
    } catch (const GraphError& error) {
        e = error.what();
    }
    EXPECT_NE(
        e.find("pass 'deep' storage-write of resource 'pyramid': mip range starts at 4 but it has 4 mip "
               "level(s)"),
        std::string::npos)
        << e;
}
