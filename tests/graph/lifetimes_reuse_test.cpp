// cull() walks a forward graph's accesses for planLifetimes too (traceForward), order()
// writes a forward graph's plans through a spare entry, and planLifetimes takes a plain
// texture's layers from validate()'s key instead of the declaration. One compiler fed a
// mix of forward and out-of-order graphs, with culled passes, histories, imports and
// layers changed in place, must give exactly what a fresh compile gives every time.
#include "graph/graph_export.h"
#include "graph_fixtures.h"

#include <functional>
#include <string>
#include <vector>

namespace glint::testing {
namespace {

using namespace graph;

// Forward: every reader comes after the writer of what it reads. "unread" is culled, and
// "tail" keeps "a" alive past "mid"; the history pair and the imported texture are roots.
GraphDesc forwardFrame(uint32_t layers) {
    RenderGraph g({64, 32});
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {64, 32}, 1, ImportedState::leftForTransferRead());
    auto a = g.createTexture("a", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(), 1, layers});
    auto b = g.createTexture("b", {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(0.5f, 0.5f)});
    auto unused = g.createTexture("unused", rgba8());
    auto history =
        g.createHistoryTexture("accum", {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(), 1, layers});
    auto stats = g.createBuffer("stats", {256});
    g.addPass(
        "first", PassKind::Graphics, [&](PassBuilder& p) { a = p.colorAttachment(a, ClearValue{}); }, noop);
    g.addPass(
        "unread", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a);
            unused = p.writeStorage(unused);
        },
        noop);
    g.addPass(
        "mid", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a);
            p.sample(history.previous);
            b = p.writeStorage(b);
            stats = p.write(stats, Access::StorageWrite);
            history.current = p.writeStorage(history.current);
        },
        noop);
    g.addPass(
        "tail", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(b);
            p.sample(a);
            p.read(stats, Access::StorageRead);
            out = p.writeStorage(out);
        },
        noop);
    g.markOutput(out);
    return g.desc();
}

// Not forward: "read" is declared after W2 but must run before it (plan_bugs_test.cpp, B2),
// with the writer in between (W1) culled.
GraphDesc outOfOrderFrame() {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}, 1, ImportedState::leftForTransferRead());
    TextureHandle v1, v2;
    g.addPass(
        "P0", PassKind::Graphics, [&](PassBuilder& b) { v1 = b.colorAttachment(t, ClearValue{}); }, noop);
    g.addPass(
        "W1", PassKind::Graphics, [&](PassBuilder& b) { v2 = b.colorAttachment(v1); }, noop);
    g.addPass(
        "W2", PassKind::Graphics,
        [&](PassBuilder& b) {
            (void)b.colorAttachment(v2, ClearValue{});
            b.sideEffect();
        },
        noop);
    g.addPass(
        "read", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(v1);
            out = b.writeStorage(out);
        },
        noop);
    return g.desc();
}

TEST(LifetimesReuse, MixedFramesCompileAsFresh) {
    std::vector<GraphDesc> frames = {forwardFrame(1), outOfOrderFrame(), forwardFrame(1), forwardFrame(3),
                                     forwardFrame(3), outOfOrderFrame(), forwardFrame(2), forwardFrame(1)};
    // Layers changed in place on an import (not plain: it has no key, its layers come from
    // the declaration), and a frame where the kept passes change (nothing reads "b" any more).
    GraphDesc imported = forwardFrame(1);
    for (ResourceDecl& r : imported.resources)
        if (r.name == "out")
            r.texture.layers = 4;
    frames.push_back(imported);
    GraphDesc fewer = forwardFrame(2);
    fewer.passes.back().accesses.erase(fewer.passes.back().accesses.begin());
    frames.push_back(fewer);
    frames.push_back(forwardFrame(2));
    GraphCompiler compiler;
    CompiledGraph reused;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const CompiledGraph fresh = compileGraph(frames[i], {}, fakeRequirements);
        compiler.compile(frames[i], {}, fakeRequirements, reused);
        ASSERT_EQ(planText(frames[i], reused), planText(frames[i], fresh)) << "frame " << i;
        ASSERT_TRUE(reused == fresh) << "frame " << i;
    }
    // The test sees what it means to: culled passes, an out-of-order plan, layers.
    const CompiledGraph first = compileGraph(frames[0], {}, fakeRequirements);
    EXPECT_TRUE(first.culled[1]);
    const CompiledGraph three = compileGraph(frames[3], {}, fakeRequirements);
    EXPECT_EQ(three.resources[1].layers, 3u);
    EXPECT_EQ(three.resources[4].layers, 3u); // the history pair, both images
    EXPECT_EQ(three.resources[5].layers, 3u);
    const CompiledGraph outOfOrder = compileGraph(frames[1], {}, fakeRequirements);
    EXPECT_LT(outOfOrder.orderOf(3), outOfOrder.orderOf(2));
}

} // namespace
} // namespace glint::testing
