// The barrier plan's two paths (issue 13): a pass that names each resource once takes its
// uses in access order and sorts only the barriers that come out; a pass that names one
// twice merges its uses per subresource first. A duplicated access changes nothing in
// the plan, so each frame here is compiled as declared (single-use path) and with one of
// its accesses declared twice (merging path), and the two plans must be equal.
#include "graph_fixtures.h"

using namespace glint::graph;
using glint::testing::fakeRequirements;
using glint::testing::noop;

namespace {

// The plan of `desc`, and of `desc` with access `access` of pass `pass` declared twice.
std::pair<CompiledGraph, CompiledGraph> compileBothWays(const GraphDesc& desc, PassId pass,
                                                        std::size_t access) {
    GraphDesc twice = desc;
    twice.passes[pass].accesses.push_back(twice.passes[pass].accesses[access]);
    return {compileGraph(desc, {}, fakeRequirements), compileGraph(twice, {}, fakeRequirements)};
}

// Resources and mips of a pass's image barriers, in order.
std::vector<std::pair<ResourceId, uint32_t>> barrierOrder(const CompiledGraph& graph, uint32_t passIndex) {
    std::vector<std::pair<ResourceId, uint32_t>> order;
    for (const ImageBarrier& b : graph.passes[passIndex].barriers.images)
        order.push_back({b.resource, b.baseMip});
    return order;
}

TEST(BarrierSingleUse, ReadsOutOfResourceOrderGetBarriersInResourceOrder) {
    RenderGraph g({32, 32});
    TextureHandle t[3];
    for (int i = 0; i < 3; ++i) {
        t[i] = g.createTexture("t" + std::to_string(i), {VK_FORMAT_R8G8B8A8_UNORM});
        g.addPass(
            "write" + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& b) { t[i] = b.writeStorage(t[i]); }, noop);
    }
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {32, 32}, 1, ImportedState::leftForTransferRead());
    g.addPass(
        "gather", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t[2]);
            b.sample(t[0]);
            b.sample(t[1]);
            out = b.writeStorage(out);
        },
        noop);
    const auto [single, merged] = compileBothWays(g.desc(), 3, 0);
    const std::vector<std::pair<ResourceId, uint32_t>> expected = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
    EXPECT_EQ(barrierOrder(single, 3), expected);
    EXPECT_TRUE(single == merged);
}

TEST(BarrierSingleUse, MipsOfOneAccessMergeIntoOneBarrierOnBothPaths) {
    RenderGraph g({32, 32});
    auto pyramid = g.createTexture("pyramid", {VK_FORMAT_R32_SFLOAT, TextureSize::relative(), 3});
    auto other = g.createTexture("other", {VK_FORMAT_R8G8B8A8_UNORM});
    for (uint32_t m = 0; m < 3; ++m)
        g.addPass(
            "mip" + std::to_string(m), PassKind::Compute,
            [&](PassBuilder& b) { pyramid = b.writeStorage(pyramid, SubresourceRange::mip(m)); }, noop);
    g.addPass(
        "other", PassKind::Compute, [&](PassBuilder& b) { other = b.writeStorage(other); }, noop);
    auto out =
        g.importTexture("out", VK_FORMAT_R8G8B8A8_UNORM, {32, 32}, 1, ImportedState::leftForTransferRead());
    g.addPass(
        "read", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(other);
            b.sample(pyramid); // all three mips: one transition each, the same one
            out = b.colorAttachment(out);
        },
        noop);
    for (std::size_t access = 0; access < 2; ++access) {
        const auto [single, merged] = compileBothWays(g.desc(), 4, access);
        const uint32_t read = single.orderOf(4);
        ASSERT_NE(read, kInvalidId);
        const std::vector<ImageBarrier>& images = single.passes[read].barriers.images;
        ASSERT_EQ(images.size(), 3u); // pyramid (3 mips merged), other, out
        EXPECT_EQ(images[0].resource, 0u);
        EXPECT_EQ(images[0].mipCount, 3u);
        EXPECT_EQ(images[1].resource, 1u);
        EXPECT_TRUE(single == merged) << "access " << access << " declared twice";
    }
}

} // namespace
