// RenderGraph::reset(): a graph reused frame after frame declares exactly what a fresh
// graph would (same declarations, same plan), and its execute callbacks live in the
// graph's arena: kept until reset, copied with the graph, dropped with a failed setup.
#include "graph/detail/plan_snapshot.h"
#include "graph/graph_export.h"
#include "graph_fixtures.h"

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace glint::testing {
namespace {

using namespace graph;

// A frame with every kind of declaration; `extra` passes make the frame bigger or
// smaller than the last, so a reset graph reuses some declarations and makes others.
void declareFrame(RenderGraph& g, uint32_t extra) {
    ImportedState present;
    present.hasContent = false;
    present.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    auto output =
        g.importTexture("imported-output-with-a-long-name", VK_FORMAT_R8G8B8A8_UNORM, {64, 36}, 1, present);
    const HistoryTexture history = g.createHistoryTexture("accumulated-history", rgba8());
    auto depth = g.createTexture("depth", {VK_FORMAT_D32_SFLOAT});
    auto color = g.createTexture("a-colour-target-whose-name-needs-the-heap", rgba8());
    auto stats = g.createBuffer("statistics", {64});
    g.addPass(
        "geometry-pass-with-a-long-name", PassKind::Graphics,
        [&](PassBuilder& b) {
            color = b.colorAttachment(color, ClearValue::rgba(0.25f, 0.5f, 0.75f, 1.0f));
            depth = b.depthAttachment(depth, ClearValue::depthValue(1.0f));
        },
        noop);
    for (uint32_t i = 0; i < extra; ++i)
        g.addPass(
            "extra" + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& b) { color = b.readWriteStorage(color); }, noop);
    g.addPass(
        "resolve", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(color);
            b.sample(history.previous);
            b.sample(depth);
            (void)b.writeStorage(history.current);
            stats = b.write(stats, Access::StorageWrite);
            output = b.writeStorage(output);
            b.sideEffect();
        },
        noop);
    g.markOutput(output);
}

std::string planOf(const RenderGraph& g) {
    return planText(g.desc(), compile(g));
}

TEST(RenderGraphReuse, AResetGraphDeclaresWhatAFreshGraphDeclares) {
    RenderGraph fresh({64, 36});
    declareFrame(fresh, 2);
    RenderGraph reused({64, 36});
    for (uint32_t extra : {5u, 0u, 2u, 1u, 2u}) { // bigger, smaller, then the same frame
        reused.reset({64, 36});
        declareFrame(reused, extra);
    }
    ASSERT_EQ(reused.desc().resources.size(), fresh.desc().resources.size());
    ASSERT_EQ(reused.desc().passes.size(), fresh.desc().passes.size());
    for (std::size_t r = 0; r < fresh.desc().resources.size(); ++r) {
        EXPECT_EQ(reused.desc().resources[r].name, fresh.desc().resources[r].name);
        EXPECT_EQ(reused.latestVersion(ResourceId(r)), fresh.latestVersion(ResourceId(r)));
    }
    for (std::size_t p = 0; p < fresh.desc().passes.size(); ++p) {
        EXPECT_EQ(reused.desc().passes[p].name, fresh.desc().passes[p].name);
        EXPECT_EQ(reused.desc().passes[p].accesses.size(), fresh.desc().passes[p].accesses.size());
        EXPECT_EQ(reused.desc().passes[p].sideEffect, fresh.desc().passes[p].sideEffect);
    }
    PlanSnapshot freshFrame; // what the executor compares a frame with
    freshFrame.save(fresh.desc(), {});
    EXPECT_TRUE(freshFrame.matches(reused.desc(), {}));
    EXPECT_EQ(planOf(reused), planOf(fresh));
    // A reset to another output size is a different frame.
    reused.reset({32, 18});
    declareFrame(reused, 2);
    EXPECT_FALSE(freshFrame.matches(reused.desc(), {}));
}

TEST(RenderGraphReuse, ResetForgetsTheLastFramesHandlesAndVersions) {
    RenderGraph g({64, 36});
    declareFrame(g, 3);
    const TextureHandle stale{4, 4}; // the colour target at the version three extras made
    g.reset({64, 36});
    const auto t = g.createTexture("only", rgba8());
    EXPECT_EQ(g.desc().resources.size(), 1u);
    EXPECT_EQ(g.latestVersion(t.id), 0u);
    EXPECT_TRUE(g.desc().outputs.empty());
    EXPECT_THROW(g.addPass(
                     "late", PassKind::Compute, [&](PassBuilder& b) { b.sample(stale); }, noop),
                 GraphError);
    EXPECT_TRUE(g.desc().passes.empty());
}

// A callable bigger than std::function's inline buffer, which counts its live copies.
struct BigCallable {
    std::shared_ptr<int> alive;
    std::array<char, 200> padding{};
    void operator()(PassContext&) const {}
};

TEST(RenderGraphReuse, ExecuteCallbacksLiveUntilResetAndCopyWithTheGraph) {
    const auto alive = std::make_shared<int>(0);
    RenderGraph g({64, 36});
    auto t = g.createTexture("t", rgba8());
    for (int i = 0; i < 100; ++i) // more than one arena block
        g.addPass(
            "p" + std::to_string(i), PassKind::Compute, [&](PassBuilder& b) { t = b.readWriteStorage(t); },
            BigCallable{alive, {}});
    const PassId empty = g.addPass(
        "records-nothing", PassKind::Compute, [&](PassBuilder& b) { b.sample(t); }, ExecuteFn{});
    EXPECT_EQ(alive.use_count(), 101);
    EXPECT_TRUE(static_cast<bool>(g.executeFn(0)));
    EXPECT_TRUE(static_cast<bool>(g.executeFn(99)));
    EXPECT_FALSE(static_cast<bool>(g.executeFn(empty)));
    {
        const RenderGraph copy = g;
        EXPECT_EQ(alive.use_count(), 201);
        EXPECT_TRUE(static_cast<bool>(copy.executeFn(42)));
        EXPECT_FALSE(static_cast<bool>(copy.executeFn(empty)));
    }
    EXPECT_EQ(alive.use_count(), 101);
    RenderGraph moved = std::move(g);
    EXPECT_EQ(alive.use_count(), 101);
    moved.reset({64, 36});
    EXPECT_EQ(alive.use_count(), 1);
}

void sampleNothing(PassBuilder& b) {
    b.sideEffect();
}

// Over-aligned captures get their alignment in the arena: each copy checks its own
// address when it is destroyed (at reset, for the arena's copies).
struct alignas(64) AlignedCallable {
    std::shared_ptr<int> alive;
    std::shared_ptr<int> misaligned;
    AlignedCallable(std::shared_ptr<int> a, std::shared_ptr<int> m)
        : alive(std::move(a)), misaligned(std::move(m)) {}
    AlignedCallable(const AlignedCallable&) = default;
    AlignedCallable(AlignedCallable&&) = default;
    ~AlignedCallable() {
        if (misaligned && reinterpret_cast<std::uintptr_t>(this) % 64 != 0)
            ++*misaligned;
    }
    void operator()(PassContext&) const {}
};

TEST(RenderGraphReuse, PlainFunctionsAndOverAlignedCallablesAreAccepted) {
    const auto alive = std::make_shared<int>(0);
    const auto misaligned = std::make_shared<int>(0);
    RenderGraph g({64, 36});
    for (int frame = 0; frame < 3; ++frame) {
        g.reset({64, 36});
        for (int i = 0; i < 300; ++i) // past one arena block of 16 KiB
            g.addPass("aligned" + std::to_string(i), PassKind::Compute, sampleNothing,
                      AlignedCallable{alive, misaligned});
        g.addPass("function", PassKind::Compute, sampleNothing, noop);
        EXPECT_EQ(alive.use_count(), 301);
        EXPECT_TRUE(g.desc().passes.back().sideEffect);
        EXPECT_TRUE(static_cast<bool>(g.executeFn(300)));
    }
    g.reset({64, 36});
    EXPECT_EQ(alive.use_count(), 1);
    EXPECT_EQ(*misaligned, 0);
}

TEST(RenderGraphReuse, AFailedSetupDropsTheCallbacksItsNestedPassesStored) {
    const auto alive = std::make_shared<int>(0);
    RenderGraph g({64, 36});
    g.reset({64, 36});
    auto t = g.createTexture("t", rgba8());
    g.addPass(
        "kept", PassKind::Compute, [&](PassBuilder& b) { t = b.writeStorage(t); }, BigCallable{alive, {}});
    EXPECT_THROW(g.addPass(
                     "throws", PassKind::Compute,
                     [&](PassBuilder& b) {
                         b.sample(t);
                         g.addPass(
                             "nested", PassKind::Compute, [&](PassBuilder& n) { n.sample(t); },
                             BigCallable{alive, {}});
                         throw std::runtime_error("user setup failed");
                     },
                     BigCallable{alive, {}}),
                 std::runtime_error);
    EXPECT_EQ(alive.use_count(), 2);
    EXPECT_EQ(g.desc().passes.size(), 1u);
    const PassId next = g.addPass(
        "next", PassKind::Compute, [&](PassBuilder& b) { b.sample(t); }, BigCallable{alive, {}});
    EXPECT_EQ(next, 1u);
    EXPECT_TRUE(static_cast<bool>(g.executeFn(next)));
    EXPECT_EQ(alive.use_count(), 3);
}

} // namespace
} // namespace glint::testing
