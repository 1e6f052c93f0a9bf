// Property test (issue #17): random graphs that read older versions, write single mips,
// clear, copy, use imports in every initial state, history textures, side-effect passes
// and culled writers in between. Every graph that compiles must pass the independent
// plan checker (plan_checker.h), with aliasing on and off. GLINT_PROPERTY_SEEDS=N runs
// N seeds (default 10000, the fast CI run).
#include "graph/detail/compile_phases.h"
#include "graph/graph_export.h"
#include "graph_fixtures.h"
#include "plan_checker.h"
#include "synthetic_graph.h"

#include <algorithm>
#include <cstdlib>
#include <random>

using namespace glint::graph;
using glint::testing::checkPlan;
using glint::testing::noop;

namespace {

struct Stats {
    uint32_t compiled = 0, rejected = 0, culled = 0, aliased = 0, oldReads = 0, history = 0, imports = 0;
};

struct Generator {
    explicit Generator(uint32_t seed) : rng(seed) {}
    std::mt19937 rng;
    uint32_t pick(uint32_t n) { return static_cast<uint32_t>(rng() % n); }
};

RenderGraph randomGraph(uint32_t seed, Stats& stats) {
    Generator gen(seed);
    auto pick = [&](uint32_t n) { return gen.pick(n); };
    RenderGraph g({16, 16});
    struct Res {
        std::vector<TextureHandle> versions; // every handle the graph gave out, oldest first
        uint32_t mips = 1;
        bool initial = false;
        bool storage = true;
    };
    std::vector<Res> res;
    const VkImageLayout importLayouts[] = {
        VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkPipelineStageFlags2 importStages[] = {
        VK_PIPELINE_STAGE_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT};
    const uint32_t count = 2 + pick(6);
    for (uint32_t i = 0; i < count; ++i) {
        const std::string name = "r" + std::to_string(i);
        Res r;
        const uint32_t kind = pick(6);
        if (kind == 0) { // import, in any initial state
            ImportedState s;
            s.hasContent = pick(3) != 0;
            s.initialLayout = s.hasContent ? importLayouts[pick(5)] : VK_IMAGE_LAYOUT_UNDEFINED;
            s.initialStage = importStages[pick(4)];
            s.initialAccess = s.initialStage ? VK_ACCESS_2_MEMORY_WRITE_BIT : VK_ACCESS_2_NONE;
            if (pick(2))
                s.finalLayout = importLayouts[pick(5)];
            r.mips = 1 + pick(3);
            r.initial = s.hasContent;
            r.versions.push_back(g.importTexture(name, VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, r.mips, s));
            ++stats.imports;
            res.push_back(r);
        } else if (kind == 1) { // history pair: `current` and `previous` (initial content)
            const auto h =
                g.createHistoryTexture(name, {VK_FORMAT_R8G8B8A8_UNORM},
                                       pick(2) ? VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_GENERAL);
            r.versions.push_back(h.current);
            res.push_back(r);
            Res prev;
            prev.versions.push_back(h.previous);
            prev.initial = true;
            res.push_back(prev);
            ++stats.history;
        } else {
            r.mips = pick(3) == 0 ? 3 : 1;
            const bool half = pick(3) == 0;
            r.versions.push_back(g.createTexture(
                name, {VK_FORMAT_R8G8B8A8_UNORM,
                       TextureSize::relative(half ? 0.5f : 1.0f, half ? 0.5f : 1.0f), r.mips}));
            res.push_back(r);
        }
    }
    auto rangeFor = [&](const Res& r) {
        return r.mips > 1 && pick(2) ? SubresourceRange::mip(pick(r.mips)) : SubresourceRange{};
    };
    const uint32_t passes = 3 + pick(12);
    for (uint32_t p = 0; p < passes; ++p) {
        const uint32_t k = pick(5);
        const PassKind kind = k == 0 ? PassKind::Graphics : k == 1 ? PassKind::Transfer : PassKind::Compute;
        const uint32_t target = pick(static_cast<uint32_t>(res.size()));
        g.addPass(
            "p" + std::to_string(p), kind,
            [&](PassBuilder& b) {
                for (uint32_t n = pick(3); n > 0; --n) {
                    const uint32_t ri = pick(static_cast<uint32_t>(res.size()));
                    Res& r = res[ri];
                    if (ri == target)
                        continue;
                    const uint32_t v = pick(static_cast<uint32_t>(r.versions.size()));
                    if (v == 0 && !r.initial)
                        continue;
                    stats.oldReads += v + 1 < r.versions.size();
                    if (kind == PassKind::Transfer)
                        b.copySource(r.versions[v]);
                    else if (pick(2))
                        b.sample(r.versions[v], rangeFor(r));
                    else
                        b.readStorage(r.versions[v], rangeFor(r));
                }
                Res& t = res[target];
                const TextureHandle latest = t.versions.back();
                if (kind == PassKind::Graphics) {
                    const uint32_t mip = t.mips > 1 ? pick(t.mips) : 0;
                    t.versions.push_back(
                        b.colorAttachment(latest, pick(2) ? std::optional(ClearValue{}) : std::nullopt, mip));
                } else if (kind == PassKind::Transfer) {
                    t.versions.push_back(b.copyDestination(latest));
                } else if (pick(4) == 0) {
                    t.versions.push_back(b.readWriteStorage(latest, rangeFor(t)));
                } else {
                    t.versions.push_back(b.writeStorage(latest, rangeFor(t)));
                }
                if (pick(5) == 0)
                    b.sideEffect();
            },
            noop);
    }
    for (Res& r : res)
        if (r.versions.size() > 1 && pick(3) == 0)
            g.markOutput(r.versions.back());
    return g;
}

uint32_t seedCount() {
    if (const char* env = std::getenv("GLINT_PROPERTY_SEEDS"))
        return static_cast<uint32_t>(std::strtoul(env, nullptr, 10));
    return 10000;
}

} // namespace

TEST(GraphProperty, RandomGraphsPassTheIndependentPlanChecker) {
    Stats stats;
    const uint32_t seeds = seedCount();
    for (uint32_t seed = 1; seed <= seeds; ++seed) {
        const RenderGraph g = randomGraph(seed, stats);
        for (bool aliasing : {true, false}) {
            CompiledGraph c;
            try {
                c = glint::testing::compile(g, aliasing);
            } catch (const GraphError&) {
                stats.rejected += aliasing; // invalid declarations (cycles, unwritten mips, ...)
                break;
            }
            const std::vector<std::string> problems = checkPlan(g.desc(), c);
            ASSERT_TRUE(problems.empty())
                << "seed " << seed << (aliasing ? " (aliasing)" : "") << ": " << problems.size()
                << " problem(s), first: " << problems.front() << "\nplan:\n"
                << planText(g.desc(), c);
            if (aliasing) {
                ++stats.compiled;
                stats.culled += c.passes.size() < g.desc().passes.size();
                stats.aliased += c.memory.bytesWithAliasing < c.memory.bytesWithoutAliasing;
            }
        }
    }
    std::printf(
        "property: %u seeds, %u compiled, %u rejected, %u with culling, %u with aliasing, %u old-version "
        "reads, %u histories, %u imports\n",
        seeds, stats.compiled, stats.rejected, stats.culled, stats.aliased, stats.oldReads, stats.history,
        stats.imports);
    // The generator must exercise what the checker is about.
    EXPECT_GT(stats.compiled, seeds / 3);
    EXPECT_GT(stats.culled, seeds / 10);
    EXPECT_GT(stats.aliased, seeds / 20);
    EXPECT_GT(stats.oldReads, seeds / 10);
}

// Aliased memory taken over through a chain of occupants (seed 327: r3 takes over r0's
// memory but touches only its mip 1, then r5 takes over r3's). r3's barrier makes r0's
// writes available only in the subresource it names, so r5 must wait for r0's writes
// itself: compile_memory.cpp's waits are the closure over every earlier occupant. The
// whole property run checks this too; this test names the case.
TEST(GraphProperty, AliasedMemoryTakeOverWaitsForEveryEarlierOccupant) {
    Stats stats;
    const RenderGraph g = randomGraph(327, stats);
    const CompiledGraph c = glint::testing::compile(g, true);
    const std::vector<std::string> problems = checkPlan(g.desc(), c);
    EXPECT_TRUE(problems.empty()) << problems.front() << "\nplan:\n" << planText(g.desc(), c);
}

// One GraphCompiler and one CompiledGraph reused across thousands of different graphs
// (and across compiles that throw) give exactly the plan a fresh compile gives: the
// in-place reuse leaves nothing of an earlier graph behind.
TEST(GraphProperty, ReusedCompilerAndPlanMatchAFreshCompile) {
    Stats stats;
    GraphCompiler compiler;
    CompiledGraph reused;
    uint32_t compared = 0;
    for (uint32_t seed = 1; seed <= std::min(seedCount(), 3000u); ++seed) {
        const RenderGraph g = randomGraph(seed, stats);
        for (const bool aliasing : {true, false}) {
            CompileOptions options;
            options.aliasing = aliasing;
            CompiledGraph fresh;
            std::string freshError, reusedError;
            try {
                fresh = compileGraph(g.desc(), options, glint::testing::fakeRequirements);
            } catch (const GraphError& e) {
                freshError = e.what();
            }
            try {
                compiler.compile(g.desc(), options, glint::testing::fakeRequirements, reused);
            } catch (const GraphError& e) {
                reusedError = e.what();
            }
            ASSERT_EQ(freshError, reusedError) << "seed " << seed;
            if (!freshError.empty())
                continue;
            ASSERT_TRUE(fresh == reused) << "seed " << seed << (aliasing ? " (aliasing)" : "") << "\nfresh:\n"
                                         << planText(g.desc(), fresh) << "\nreused:\n"
                                         << planText(g.desc(), reused);
            ++compared;
        }
    }
    EXPECT_GT(compared, 1000u);
}

// order() builds its edges from validate()'s instead of a second dependencyEdges() pass
// with the culled passes left out; on every random graph (culled writers between readers
// and the next surviving writer included) both give the same edge lists. Where every edge
// goes to a later-declared pass, order() builds none and takes the survivors in declaration
// order: then every edge of the fresh build goes forward too, and that is Kahn's order.
TEST(GraphProperty, OrderEdgesFromValidateEqualAFreshBuildWithCulling) {
    Stats stats;
    uint32_t withCulling = 0, backward = 0;
    for (uint32_t seed = 1; seed <= std::min(seedCount(), 3000u); ++seed) {
        const RenderGraph g = randomGraph(seed, stats);
        detail::Workspace ws;
        try {
            detail::validate(g.desc(), ws);
        } catch (const GraphError&) {
            continue;
        }
        CompiledGraph c;
        detail::cull(g.desc(), ws, c.culled);
        detail::order(g.desc(), ws, c.culled, c);
        detail::Workspace scratch;
        detail::EdgeLists expected;
        detail::dependencyEdges(g.desc(), ws.index, c.culled, scratch, expected);
        if (!ws.index.forward) {
            ASSERT_EQ(ws.orderEdges, expected) << "seed " << seed;
            ++backward;
        } else {
            for (PassId from = 0; from < expected.rows(); ++from)
                for (const PassId* to = expected.rowBegin(from); to != expected.rowEnd(from); ++to)
                    ASSERT_LT(from, *to) << "seed " << seed;
            const std::vector<PassId>& executed = ws.executionOrder; // planBarriers copies it
            ASSERT_EQ(executed.size(), c.passes.size()) << "seed " << seed;
            for (std::size_t i = 1; i < executed.size(); ++i)
                ASSERT_LT(executed[i - 1], executed[i]) << "seed " << seed;
        }
        withCulling += std::count(c.culled.begin(), c.culled.end(), true) > 0;
    }
    EXPECT_GT(withCulling, 100u);
    EXPECT_GT(backward, 100u);
}

// validate() computes each version's per-mip content in its access loop while writes come
// in version order, and leaves the rest to trackContent(), which computes it from the
// access records alone. On every random graph both give the same content and the same
// verdict on whether every edge goes forward.
TEST(GraphProperty, ContentFromTheAccessLoopEqualsTrackContent) {
    Stats stats;
    uint32_t compared = 0;
    for (uint32_t seed = 1; seed <= std::min(seedCount(), 3000u); ++seed) {
        const RenderGraph g = randomGraph(seed, stats);
        detail::Workspace ws;
        try {
            detail::validate(g.desc(), ws);
        } catch (const GraphError&) {
            continue;
        }
        const std::vector<PassId> content = ws.index.content;
        const bool forward = ws.index.forward;
        ASSERT_TRUE(detail::trackContent(g.desc(), ws)) << "seed " << seed;
        ASSERT_EQ(ws.index.content, content) << "seed " << seed;
        ASSERT_EQ(ws.index.forward, forward) << "seed " << seed;
        ++compared;
    }
    EXPECT_GT(compared, 1000u);
}

// A hand-built graph may write version 1 before version 0 is written (declaration order is
// not version order): the content comes from trackContent(), the order from the edges.
TEST(GraphProperty, WritesOutOfVersionOrderCompile) {
    GraphDesc d;
    d.outputExtent = {8, 8};
    d.resources.push_back({.name = "r", .texture = {VK_FORMAT_R8G8B8A8_UNORM}});
    d.passes.push_back({"second", PassKind::Compute, {{0, 1, Access::StorageWrite}}});
    d.passes.push_back({"first", PassKind::Compute, {{0, 0, Access::StorageWrite}}});
    d.passes.push_back({"reader", PassKind::Compute, {{0, 2, Access::SampledRead}}, true});
    const CompiledGraph c = compileGraph(d, {}, glint::testing::fakeRequirements);
    ASSERT_EQ(c.passes.size(), 3u);
    EXPECT_EQ(c.passes[0].pass, 1u);
    EXPECT_EQ(c.passes[1].pass, 0u);
    EXPECT_EQ(c.passes[2].pass, 2u);
    EXPECT_TRUE(checkPlan(d, c).empty());
    // Reading version 1 of a resource whose version 0 is only written later still needs it.
    d.passes.push_back({"late", PassKind::Compute, {{0, 1, Access::SampledRead}}, true});
    const CompiledGraph late = compileGraph(d, {}, glint::testing::fakeRequirements);
    EXPECT_LT(late.orderOf(1), late.orderOf(3));
    EXPECT_LT(late.orderOf(3), late.orderOf(0)); // and runs before version 1 is overwritten
    EXPECT_TRUE(checkPlan(d, late).empty());
}

// The compiler is reworked for speed (issue 13) under the rule that its outputs stay as
// they are: every plan text (aliasing on and off) and every error message of the random
// graphs and of the benchmark's synthetic frames, folded into one FNV-1a digest. A change that alters a plan
// or a message on purpose updates kPlanDigest (GLINT_PRINT_PLAN_DIGEST=1 prints the new value) and says why
// in its commit; the plan checker above says whether the new plans are still right.
TEST(GraphProperty, PlanTextsAndErrorsOfRandomGraphsAreUnchanged) {
    constexpr uint64_t kPlanDigest = 0x6d470abf156f81b2ull;
    uint64_t digest = 1469598103934665603ull;
    auto fold = [&](const std::string& text) {
        for (const char c : text)
            digest = (digest ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        digest = (digest ^ 0xffu) * 1099511628211ull; // a separator: "ab"+"c" differs from "a"+"bc"
    };
    Stats stats;
    GraphCompiler compiler;
    CompiledGraph plan;
    const uint32_t seeds = 10000; // fixed, whatever GLINT_PROPERTY_SEEDS says: the digest covers these
    for (uint32_t seed = 1; seed <= seeds; ++seed) {
        const RenderGraph g = randomGraph(seed, stats);
        for (const bool aliasing : {true, false}) {
            CompileOptions options;
            options.aliasing = aliasing;
            try {
                compiler.compile(g.desc(), options, glint::testing::fakeRequirements, plan);
                fold(planText(g.desc(), plan));
            } catch (const GraphError& e) {
                fold(std::string("error: ") + e.what());
            }
        }
    }
    for (const uint32_t passes : {10u, 100u, 1000u, 3000u}) { // edge lists and free lists past any small size
        const RenderGraph g = glint::bench::syntheticGraph(passes, 4, 42);
        for (const bool aliasing : {true, false}) {
            CompileOptions options;
            options.aliasing = aliasing;
            compiler.compile(g.desc(), options, glint::bench::syntheticRequirements, plan);
            fold(planText(g.desc(), plan));
        }
    }
    if (std::getenv("GLINT_PRINT_PLAN_DIGEST"))
        std::printf("plan digest: 0x%016llx\n", static_cast<unsigned long long>(digest));
    EXPECT_EQ(digest, kPlanDigest) << "a plan text or an error message of the random graphs changed";
}
