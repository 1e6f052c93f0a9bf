// Semantic cases of other frame graphs, expressed in glint (issue #17, deliver 3). Each
// test names the peer case it mirrors; the code is glint's own. Every plan also goes
// through the independent plan checker.
#include "graph_fixtures.h"
#include "plan_checker.h"

using namespace glint::graph;
using glint::testing::checkPlan;
using glint::testing::compile;
using glint::testing::compileError;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

void expectSound(const RenderGraph& g, const CompiledGraph& c) {
    const auto problems = checkPlan(g.desc(), c);
    EXPECT_TRUE(problems.empty()) << problems.front();
}

} // namespace

// Filament, filament/test/filament_framegraph_test.cpp: SimpleRenderPass (a presented
// render target is rendered) and SimpleRenderAndPostProcessPasses (render, then a post
// process that reads it; both run, in that order).
TEST(PeerCases, FilamentRenderThenPostProcess) {
    RenderGraph g({32, 32});
    auto color = g.createTexture("renderTarget", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto post = g.createTexture("post", {VK_FORMAT_R16G16B16A16_SFLOAT});
    const PassId render = g.addPass(
        "Render", PassKind::Graphics, [&](PassBuilder& b) { color = b.colorAttachment(color, ClearValue{}); },
        noop);
    const PassId postProcess = g.addPass(
        "PostProcess", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(color);
            post = b.writeStorage(post);
        },
        noop);
    g.markOutput(post);
    const CompiledGraph c = compile(g);
    ASSERT_EQ(c.passes.size(), 2u);
    EXPECT_LT(c.orderOf(render), c.orderOf(postProcess));
    EXPECT_EQ(c.passes[0].attachments.at(0).store, VK_ATTACHMENT_STORE_OP_STORE);
    expectSound(g, c);
}

// Filament SimpleRenderPassReadWrite: reading the handle a pass itself just wrote. Filament
// accepts it with its own semantics; glint rejects it (the read would race the write).
TEST(PeerCases, FilamentReadOfOwnWriteIsRejected) {
    RenderGraph g({32, 32});
    auto t = g.createTexture("renderTarget", rgba8());
    g.addPass(
        "Render", PassKind::Compute,
        [&](PassBuilder& b) {
            auto written = b.writeStorage(t);
            b.readStorage(written);
            g.markOutput(written);
        },
        noop);
    EXPECT_NE(compileError(g.desc()).find("reads its own output"), std::string::npos);
}

// Filament SimplePassCulling: a pass whose output nobody presents is culled, the others run.
TEST(PeerCases, FilamentSimplePassCulling) {
    RenderGraph g({32, 32});
    auto target = g.createTexture("renderTarget", rgba8());
    auto post = g.createTexture("postprocess-renderTarget", rgba8());
    auto unused = g.createTexture("unused-rendertarget", rgba8());
    g.addPass(
        "Render", PassKind::Compute, [&](PassBuilder& b) { target = b.writeStorage(target); }, noop);
    g.addPass(
        "PostProcess", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(target);
            post = b.writeStorage(post);
        },
        noop);
    const PassId culled = g.addPass(
        "CulledPass", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(target);
            unused = b.writeStorage(unused);
        },
        noop);
    g.markOutput(post);
    const CompiledGraph c = compile(g);
    EXPECT_EQ(c.passes.size(), 2u);
    EXPECT_TRUE(c.culled[culled]);
    EXPECT_FALSE(c.resources[unused.id].used);
    expectSound(g, c);
}

// Filament BadGraph: writing an already-overwritten handle again (two writers of one
// version) is refused instead of giving an undefined order.
TEST(PeerCases, FilamentBadGraphTwoWritersOfOneVersion) {
    RenderGraph g({32, 32});
    auto a = g.createTexture("A", rgba8());
    g.addPass(
        "R0", PassKind::Compute, [&](PassBuilder& b) { a = b.writeStorage(a); }, noop);
    const TextureHandle r0 = a;
    g.addPass(
        "R1", PassKind::Compute, [&](PassBuilder& b) { g.markOutput(b.readWriteStorage(r0)); }, noop);
    g.addPass(
        "R2", PassKind::Compute, [&](PassBuilder& b) { (void)b.readWriteStorage(r0); }, noop);
    EXPECT_NE(compileError(g.desc()).find("is written by both pass 'R1' and pass 'R2'"), std::string::npos);
}

// Filament ComplexGraph: depth pre-pass, G-buffer that keeps writing the depth, lighting
// presented; a "buggy" pass reading depth is presented too, a convolution pass that
// nobody reads is culled.
TEST(PeerCases, FilamentComplexGraph) {
    RenderGraph g({32, 32});
    auto depth = g.createTexture("Depth Buffer", {VK_FORMAT_D32_SFLOAT});
    auto buggy = g.createTexture("Buggy output", rgba8());
    auto gb0 = g.createTexture("Gbuffer 1", rgba8());
    auto gb1 = g.createTexture("Gbuffer 2", rgba8());
    auto gb2 = g.createTexture("Gbuffer 3", rgba8());
    auto lighting = g.createTexture("Lighting buffer", rgba8());
    auto probe = g.createTexture("Reflection probe", rgba8());
    g.addPass(
        "Depth pass", PassKind::Graphics,
        [&](PassBuilder& b) { depth = b.depthAttachment(depth, ClearValue{}); }, noop);
    const TextureHandle prepass = depth;
    g.addPass(
        "Bug", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(prepass);
            buggy = b.writeStorage(buggy);
        },
        noop);
    g.markOutput(buggy);
    g.addPass(
        "Gbuffer pass", PassKind::Graphics,
        [&](PassBuilder& b) {
            depth = b.depthAttachment(depth);
            gb0 = b.colorAttachment(gb0, ClearValue{});
            gb1 = b.colorAttachment(gb1, ClearValue{});
            gb2 = b.colorAttachment(gb2, ClearValue{});
        },
        noop);
    g.addPass(
        "Lighting pass", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth);
            b.sample(gb0);
            b.sample(gb1);
            b.sample(gb2);
            lighting = b.writeStorage(lighting);
        },
        noop);
    const PassId convolution = g.addPass(
        "Convolution", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(gb2);
            probe = b.writeStorage(probe);
        },
        noop);
    g.markOutput(lighting);
    const CompiledGraph c = compile(g);
    EXPECT_TRUE(c.culled[convolution]);
    EXPECT_EQ(c.passes.size(), 4u);
    // The Bug pass samples the pre-pass depth: it must run before the G-buffer pass
    // writes depth again (write after read).
    EXPECT_LT(c.orderOf(1), c.orderOf(2));
    expectSound(g, c);
}

// skaarj1989/FrameGraph's side-effect and imported-resource semantics (as its README
// describes them; not a one-to-one port of a test file): a pass with a side effect survives although nothing
// reads its output; a pass writing an imported resource survives; a pass feeding only a culled pass is
// culled.
TEST(PeerCases, SideEffectsAndImportsSurviveCulling) {
    RenderGraph g({16, 16});
    auto backbuffer = g.importTexture("backbuffer", VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, 1,
                                      ImportedState::leftForTransferRead());
    auto scratch = g.createTexture("scratch", rgba8());
    auto feed = g.createTexture("feed", rgba8());
    const PassId effect = g.addPass(
        "readback", PassKind::Compute,
        [&](PassBuilder& b) {
            scratch = b.writeStorage(scratch);
            b.sideEffect();
        },
        noop);
    const PassId feeder = g.addPass(
        "feeder", PassKind::Compute, [&](PassBuilder& b) { feed = b.writeStorage(feed); }, noop);
    const PassId consumer = g.addPass(
        "consumer", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(feed);
            (void)b.writeStorage(g.createTexture("dropped", rgba8()));
        },
        noop);
    const PassId present = g.addPass(
        "present", PassKind::Graphics,
        [&](PassBuilder& b) { backbuffer = b.colorAttachment(backbuffer, ClearValue{}); }, noop);
    const CompiledGraph c = compile(g);
    EXPECT_FALSE(c.culled[effect]);
    EXPECT_FALSE(c.culled[present]);
    EXPECT_TRUE(c.culled[feeder]);
    EXPECT_TRUE(c.culled[consumer]);
    expectSound(g, c);
}

// A post-process chain over subresources (bloom: downsample per mip, then upsample back),
// glint's own case for what DragonJoker/RenderGraph's mip-generation graphs exercise (not
// ported from its files): each level written, then read by the next pass.
TEST(PeerCases, BloomPyramidDownThenUp) {
    RenderGraph g({64, 64});
    auto scene = g.createTexture("scene", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto bloom =
        g.createTexture("bloom", {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(0.5f, 0.5f), 4});
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}, 1, ImportedState::leftForTransferRead());
    g.addPass(
        "scene", PassKind::Graphics, [&](PassBuilder& b) { scene = b.colorAttachment(scene, ClearValue{}); },
        noop);
    g.addPass(
        "bloom-down0", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(scene);
            bloom = b.writeStorage(bloom, SubresourceRange::mip(0));
        },
        noop);
    for (uint32_t m = 1; m < 4; ++m)
        g.addPass(
            "bloom-down" + std::to_string(m), PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(bloom, SubresourceRange::mip(m - 1));
                bloom = b.writeStorage(bloom, SubresourceRange::mip(m));
            },
            noop);
    for (uint32_t m = 3; m > 0; --m)
        g.addPass(
            "bloom-up" + std::to_string(m - 1), PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(bloom, SubresourceRange::mip(m));
                bloom = b.readWriteStorage(bloom, SubresourceRange::mip(m - 1));
            },
            noop);
    g.addPass(
        "tonemap", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(scene);
            b.sample(bloom, SubresourceRange::mip(0));
            out = b.colorAttachment(out);
        },
        noop);
    const CompiledGraph c = compile(g);
    EXPECT_EQ(c.passes.size(), g.desc().passes.size());
    expectSound(g, c);
}
