// A resource that takes over memory must wait, in its first barriers, for every earlier
// resident of any byte it covers, not only for the last occupant of the slot it lands in:
// a slot can be bigger than its last occupant, and the bytes beyond that occupant were
// last used by older residents (issue 15: WRITE-AFTER-READ with --ssr hiz --view hitmask).
#include "graph_fixtures.h"

#include <algorithm>
#include <map>

using namespace glint::graph;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

// Sizes by resource name; the "token" textures that only order the passes live in a
// memory type of their own, so they never share the block under test.
struct Sizes {
    std::map<std::string, VkDeviceSize> bytes;
    MemoryRequirements operator()(ResourceId, const ResourceDecl& decl, const ResourcePlan&) const {
        auto it = bytes.find(decl.name);
        if (it == bytes.end())
            return {64, 1, 0b10};
        return {it->second, 1, 0b01};
    }
};

const ImageBarrier* firstBarrier(const CompiledGraph& c, ResourceId r) {
    for (const PassPlan& p : c.passes)
        for (const ImageBarrier& b : p.barriers.images)
            if (b.resource == r)
                return &b;
    return nullptr;
}

// a and b are written by a compute pass and sampled by a graphics pass, side by side; c
// (smaller than a + b) then takes the merged run of their two slots, and d (as big as
// a + b) takes the merged slot after c: the bytes of b that c does not cover were last
// read by the graphics pass, which d's first barrier must wait for. `keeper` lives
// through the whole frame right after b, so no run can simply grow at the block's end.
struct MergedSlots {
    RenderGraph g{{16, 16}};
    TextureHandle a, b, c, d, keeper;
    CompiledGraph plan;

    explicit MergedSlots(VkDeviceSize cBytes, bool aliasing = true) {
        a = g.createTexture("a", rgba8());
        b = g.createTexture("b", rgba8());
        c = g.createTexture("c", rgba8());
        d = g.createTexture("d", rgba8());
        keeper = g.createTexture("keeper", rgba8());
        auto t1 = g.createTexture("token1", rgba8());
        auto t2 = g.createTexture("token2", rgba8());
        g.addPass(
            "writeAB", PassKind::Compute,
            [&](PassBuilder& p) {
                a = p.writeStorage(a);
                b = p.writeStorage(b);
                keeper = p.writeStorage(keeper);
            },
            noop);
        g.addPass(
            "drawAB", PassKind::Graphics,
            [&](PassBuilder& p) {
                p.sample(a);
                p.sample(b);
                t1 = p.colorAttachment(t1, ClearValue{});
            },
            noop);
        g.addPass(
            "writeC", PassKind::Compute,
            [&](PassBuilder& p) {
                p.sample(t1);
                c = p.writeStorage(c);
            },
            noop);
        g.addPass(
            "readC", PassKind::Compute,
            [&](PassBuilder& p) {
                p.readStorage(c);
                t2 = p.writeStorage(t2);
            },
            noop);
        g.addPass(
            "writeD", PassKind::Compute,
            [&](PassBuilder& p) {
                p.sample(t2);
                d = p.writeStorage(d);
            },
            noop);
        g.addPass(
            "readD", PassKind::Compute,
            [&](PassBuilder& p) {
                p.readStorage(d);
                p.readStorage(keeper);
                p.sideEffect();
            },
            noop);
        CompileOptions options;
        options.aliasing = aliasing;
        plan = compileGraph(g.desc(), options,
                            Sizes{{{"a", 100}, {"b", 100}, {"c", cBytes}, {"d", 200}, {"keeper", 100}}});
    }
};

} // namespace

TEST(AliasWait, TakingAMergedSlotWaitsForEveryEarlierResidentOfItsBytes) {
    const MergedSlots m(150);
    const auto& res = m.plan.resources;
    ASSERT_EQ(res[m.c.id].memoryBlock, res[m.d.id].memoryBlock);
    ASSERT_EQ(res[m.a.id].memoryOffset, 0u);
    ASSERT_EQ(res[m.b.id].memoryOffset, 100u);
    ASSERT_EQ(res[m.keeper.id].memoryOffset, 200u);
    ASSERT_EQ(res[m.c.id].memoryOffset, 0u) << "c takes the merged run of a's and b's slots";
    ASSERT_EQ(res[m.d.id].memoryOffset, 0u) << "d takes the merged slot after c";
    EXPECT_EQ(res[m.c.id].aliasedAfter, (std::vector<ResourceId>{m.a.id, m.b.id}));
    // Bytes 0..150 were last used by c, bytes 150..200 by b.
    EXPECT_EQ(res[m.d.id].aliasedAfter, (std::vector<ResourceId>{m.b.id, m.c.id}));
    const ImageBarrier* first = firstBarrier(m.plan, m.d.id);
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->oldLayout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_NE(first->srcStage & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0u)
        << "d's first barrier must wait for drawAB's reads of b";
    EXPECT_NE(first->srcStage & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0u) << "and for c's accesses";
}

TEST(AliasWait, ASmallerOccupantDoesNotHideTheOlderResidentBeyondIt) {
    // c (60 bytes) takes a's slot alone; d then takes a's and b's slots merged and
    // covers bytes 60..100, which c never touched and a's readers used last.
    const MergedSlots m(60);
    const auto& res = m.plan.resources;
    ASSERT_EQ(res[m.c.id].memoryOffset, 0u);
    ASSERT_EQ(res[m.d.id].memoryOffset, 0u);
    EXPECT_EQ(res[m.c.id].aliasedAfter, (std::vector<ResourceId>{m.a.id}));
    EXPECT_EQ(res[m.d.id].aliasedAfter, (std::vector<ResourceId>{m.a.id, m.b.id, m.c.id}));
}

TEST(AliasWait, ExactOverwriteWaitsOnlyForTheLastResident) {
    // c as big as a + b covers all of their bytes: d waits for c alone (c waited for a, b).
    const MergedSlots m(200);
    const auto& res = m.plan.resources;
    EXPECT_EQ(res[m.c.id].aliasedAfter, (std::vector<ResourceId>{m.a.id, m.b.id}));
    EXPECT_EQ(res[m.d.id].aliasedAfter, (std::vector<ResourceId>{m.c.id}));
}

TEST(AliasWait, NoAliasingMeansNoWaits) {
    const MergedSlots m(150, false);
    for (const ResourcePlan& r : m.plan.resources)
        EXPECT_TRUE(r.aliasedAfter.empty());
}

TEST(AliasWait, EveryWaitedResidentOverlapsAndEndedBefore) {
    // Property over the merged-slot graph: each aliasedAfter entry shares a byte with the
    // resource and its lifetime ended before the resource's began.
    for (VkDeviceSize cBytes : {1u, 60u, 100u, 150u, 199u, 200u, 300u}) {
        const MergedSlots m(cBytes);
        const auto& res = m.plan.resources;
        for (ResourceId r = 0; r < res.size(); ++r)
            for (ResourceId before : res[r].aliasedAfter) {
                EXPECT_EQ(res[before].memoryBlock, res[r].memoryBlock);
                EXPECT_LT(res[before].memoryOffset, res[r].memoryOffset + res[r].memorySize);
                EXPECT_LT(res[r].memoryOffset, res[before].memoryOffset + res[before].memorySize);
                EXPECT_LT(res[before].lastUse, res[r].firstUse);
            }
    }
}

TEST(AliasWait, ABufferTakingOverMemoryGetsABarrierWithTheWait) {
    // A buffer has no layout to move out of UNDEFINED: the first use of a buffer that takes
    // over another's memory needs no barrier of its own, so the plan adds one that waits
    // for the earlier resident (what it did: a compute write and read).
    RenderGraph g{{16, 16}};
    auto first = g.createBuffer("first", {256});
    auto second = g.createBuffer("second", {256});
    auto token = g.createTexture("token", rgba8());
    g.addPass(
        "fill", PassKind::Compute, [&](PassBuilder& p) { first = p.write(first, Access::StorageWrite); },
        noop);
    g.addPass(
        "use", PassKind::Compute,
        [&](PassBuilder& p) {
            p.read(first, Access::StorageRead);
            token = p.writeStorage(token);
        },
        noop);
    g.addPass(
        "refill", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(token);
            second = p.write(second, Access::StorageWrite);
        },
        noop);
    g.addPass(
        "useAgain", PassKind::Compute,
        [&](PassBuilder& p) {
            p.read(second, Access::StorageRead);
            p.sideEffect();
        },
        noop);
    const CompiledGraph plan = compileGraph(g.desc(), {}, Sizes{{{"first", 256}, {"second", 256}}});
    EXPECT_EQ(plan.resources[second.id].aliasedAfter, (std::vector<ResourceId>{first.id}));
    const PassPlan& refill = plan.passes[plan.orderOf(2)];
    ASSERT_EQ(refill.barriers.buffers.size(), 1u);
    const BufferBarrier& b = refill.barriers.buffers[0];
    EXPECT_EQ(b.resource, second.id);
    EXPECT_EQ(b.srcStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(b.srcAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    EXPECT_EQ(b.dstStage, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(b.dstAccess, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    // Without aliasing nothing is waited for, and the fresh buffer needs no barrier.
    CompileOptions separate;
    separate.aliasing = false;
    const CompiledGraph own = compileGraph(g.desc(), separate, Sizes{{{"first", 256}, {"second", 256}}});
    EXPECT_TRUE(own.passes[own.orderOf(2)].barriers.buffers.empty());
}
