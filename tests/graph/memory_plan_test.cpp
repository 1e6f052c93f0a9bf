#include "graph/graph_export.h"
#include "graph_fixtures.h"

#include <nlohmann/json.hpp>

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

// A chain a -> b -> c -> d: a and c (and b and d) never live at the same time.
RenderGraph chain(uint32_t length) {
    RenderGraph g({128, 128});
    TextureHandle prev;
    for (uint32_t i = 0; i < length; ++i) {
        auto t = g.createTexture("t" + std::to_string(i), rgba8());
        g.addPass(
            "step" + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& b) {
                if (prev.valid())
                    b.sample(prev);
                prev = b.writeStorage(t);
            },
            noop);
    }
    g.markOutput(prev);
    return g;
}

} // namespace

TEST(MemoryPlan, ChainNeedsOnlyTwoSlotsWithAliasing) {
    const auto g = chain(6);
    const auto c = compile(g);
    const VkDeviceSize one = 128 * 128 * 4;
    EXPECT_EQ(c.memory.bytesWithoutAliasing, 6 * one);
    EXPECT_EQ(c.memory.bytesWithAliasing, 2 * one);
    ASSERT_EQ(c.memory.blocks.size(), 1u);
    EXPECT_EQ(c.memory.blocks[0].residents.size(), 6u);
    // t2 reuses t0's memory and must wait for t0's last use.
    EXPECT_EQ(c.resources[2].aliasedAfter, (std::vector<ResourceId>{0}));
    const PassPlan& step2 = c.passes[2];
    bool found = false;
    for (const ImageBarrier& b : step2.barriers.images)
        if (b.resource == 2) {
            found = true;
            EXPECT_EQ(b.oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
            EXPECT_NE(b.srcStage & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0u);
            EXPECT_NE(b.srcAccess & VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, 0u);
        }
    EXPECT_TRUE(found);
}

TEST(MemoryPlan, AliasingSwitchGivesEveryResourceItsOwnMemory) {
    const auto c = compile(chain(6), false);
    EXPECT_EQ(c.memory.bytesWithAliasing, c.memory.bytesWithoutAliasing);
    EXPECT_EQ(c.memory.blocks.size(), 6u);
    for (const ResourcePlan& r : c.resources)
        EXPECT_TRUE(r.aliasedAfter.empty());
}

TEST(MemoryPlan, RespectsAlignmentAndMemoryTypeBits) {
    RenderGraph g({10, 10});
    auto a = g.createTexture("a", rgba8());
    auto b = g.createTexture("b", rgba8());
    g.addPass(
        "both", PassKind::Compute,
        [&](PassBuilder& p) {
            a = p.writeStorage(a);
            b = p.writeStorage(b);
            p.sideEffect();
        },
        noop);
    auto requirements = [](ResourceId id, const ResourceDecl&, const ResourcePlan&) {
        return MemoryRequirements{400, 4096, id == 0 ? 0b01u : 0b10u};
    };
    const auto c = compileGraph(g.desc(), {}, requirements);
    ASSERT_EQ(c.memory.blocks.size(), 2u) << "incompatible memory types never share a block";

    auto sameType = [](ResourceId, const ResourceDecl&, const ResourcePlan&) {
        return MemoryRequirements{400, 4096, 0b11u};
    };
    const auto c2 = compileGraph(g.desc(), {}, sameType);
    ASSERT_EQ(c2.memory.blocks.size(), 1u);
    EXPECT_EQ(c2.resources[a.id].memoryOffset % 4096, 0u);
    EXPECT_EQ(c2.resources[b.id].memoryOffset % 4096, 0u);
    EXPECT_NE(c2.resources[a.id].memoryOffset, c2.resources[b.id].memoryOffset);
    EXPECT_EQ(c2.memory.bytesWithAliasing, 4096u + 400u);
}

TEST(GraphExport, DotShowsCulledPassesAndJsonCarriesThePlan) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    auto dead = g.createTexture("dead", rgba8());
    g.addPass(
        "live", PassKind::Compute, [&](PassBuilder& b) { t = b.writeStorage(t); }, noop);
    g.addPass(
        "unused", PassKind::Compute, [&](PassBuilder& b) { (void)b.writeStorage(dead); }, noop);
    g.markOutput(t);
    const auto c = compile(g);
    const std::string dot = exportDot(g.desc(), c);
    EXPECT_NE(dot.find("digraph glint"), std::string::npos);
    EXPECT_NE(dot.find("unused\\ncompute (culled)"), std::string::npos) << dot;
    EXPECT_NE(dot.find("memory plan"), std::string::npos);
    const auto json = nlohmann::json::parse(exportJson(g.desc(), c));
    EXPECT_EQ(json["passes"][1]["culled"], true);
    EXPECT_EQ(json["passes"][0]["barriers"][0]["newLayout"], "GENERAL");
    EXPECT_EQ(json["resources"][0]["memory"]["offset"], 0);
    EXPECT_EQ(json["memory"]["bytesWithoutAliasing"], 256u);
}

TEST(MemoryPlan, NeighbouringFreeSlotsMergeForALargerResource) {
    // Like a G-buffer: two 4-byte-per-texel targets die after lighting; the 8-byte SSR
    // output that follows takes both their slots.
    RenderGraph g({64, 64});
    auto a = g.createTexture("albedo", {VK_FORMAT_R8G8B8A8_UNORM});
    auto b = g.createTexture("material", {VK_FORMAT_R8G8B8A8_UNORM});
    auto lit = g.createTexture("lit", {VK_FORMAT_R16G16B16A16_SFLOAT});
    auto big = g.createTexture("ssr", {VK_FORMAT_R16G16B16A16_SFLOAT});
    g.addPass(
        "gbuffer", PassKind::Compute,
        [&](PassBuilder& p) {
            a = p.writeStorage(a);
            b = p.writeStorage(b);
        },
        noop);
    g.addPass(
        "lighting", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a);
            p.sample(b);
            lit = p.writeStorage(lit);
        },
        noop);
    g.addPass(
        "ssr", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(lit);
            big = p.writeStorage(big);
        },
        noop);
    g.markOutput(big);
    const auto c = compile(g);
    const VkDeviceSize small = 64 * 64 * 4;
    EXPECT_EQ(c.memory.bytesWithoutAliasing, 6 * small);
    EXPECT_EQ(c.memory.bytesWithAliasing, 4 * small) << "ssr reuses albedo + material";
    EXPECT_EQ(c.resources[big.id].aliasedAfter, (std::vector<ResourceId>{a.id, b.id}));
}
