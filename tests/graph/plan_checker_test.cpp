// The independent plan checker (plan_checker.h) on the samples' frame graphs, and proof
// that it fails when a plan is wrong (a checker that cannot fail proves nothing).
#include "graph_fixtures.h"
#include "plan_checker.h"
#include "sample_graphs.h"

#include <algorithm>

using namespace glint::graph;
using glint::testing::checkPlan;
using glint::testing::sampleFrame;
using glint::testing::SampleFrameOptions;

namespace {

CompiledGraph compileDesc(const GraphDesc& d, bool aliasing = true) {
    CompileOptions o;
    o.aliasing = aliasing;
    return compileGraph(d, o, glint::testing::fakeRequirements);
}

std::vector<SampleFrameOptions> allSampleFrames() {
    std::vector<SampleFrameOptions> all;
    for (bool deferred : {true, false})
        for (bool ssr : {false, true})
            for (bool hiz : {false, true})
                for (bool instrumented : {false, true})
                    for (bool hitMask : {false, true}) {
                        if ((!ssr && (hiz || instrumented)) || (hitMask && !instrumented))
                            continue;
                        all.push_back({deferred, ssr, hiz, instrumented, hitMask});
                    }
    return all;
}

std::string label(const SampleFrameOptions& o) {
    return std::string(o.deferred ? "deferred" : "forward") +
           (o.ssr ? (o.hiz ? " ssr=hiz" : " ssr=linear") : "") + (o.instrumented ? " instrumented" : "") +
           (o.hitMaskView ? " view=hitmask" : "");
}

PassId passNamed(const GraphDesc& d, const std::string& name) {
    for (PassId p = 0; p < d.passes.size(); ++p)
        if (d.passes[p].name == name)
            return p;
    return kInvalidId;
}

} // namespace

TEST(PlanChecker, SampleFramesArePlannedCorrectly) {
    for (const Extent e : {Extent{64, 36}, Extent{1280, 720}})
        for (const SampleFrameOptions& o : allSampleFrames())
            for (bool aliasing : {true, false}) {
                const GraphDesc d = sampleFrame(o, e);
                const CompiledGraph c = compileDesc(d, aliasing);
                // With fakeRequirements' sizes these frames merge no slots, so issue #15's
                // hazard (GPU sizes) does not show here; the property test's graphs find it.
                const std::vector<std::string> problems = checkPlan(d, c);
                EXPECT_TRUE(problems.empty())
                    << label(o) << (aliasing ? " (aliasing)" : "") << ": " << problems.front();
            }
}

TEST(PlanChecker, ReportsAMissingBarrier) {
    const GraphDesc d = sampleFrame({});
    CompiledGraph c = compileDesc(d);
    c.passes[c.orderOf(passNamed(d, "lighting"))].barriers.images.clear();
    const std::vector<std::string> problems = checkPlan(d, c);
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problems.front().find("pass 'lighting'"), std::string::npos) << problems.front();
}

TEST(PlanChecker, ReportsADiscardedStore) {
    const GraphDesc d = sampleFrame({});
    CompiledGraph c = compileDesc(d);
    for (AttachmentPlan& a : c.passes[c.orderOf(passNamed(d, "gbuffer"))].attachments)
        a.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    const std::vector<std::string> problems = checkPlan(d, c);
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
        return p.find("should see pass 'gbuffer' but sees discarded content") != std::string::npos;
    }));
}

TEST(PlanChecker, ReportsAWrongOrderAndACulledSideEffect) {
    const GraphDesc d = sampleFrame({.deferred = false, .ssr = false});
    CompiledGraph c = compileDesc(d);
    std::swap(c.passes[0], c.passes[1]); // composite before forward
    EXPECT_FALSE(checkPlan(d, c).empty());
    CompiledGraph culled = compileDesc(d);
    culled.passes.pop_back(); // composite writes the imported output: it must run
    const std::vector<std::string> problems = checkPlan(d, culled);
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
        return p.find("pass 'composite' has effects outside the graph but was culled") != std::string::npos;
    }));
}

TEST(PlanChecker, ReportsAliasedMemoryLiveTwice) {
    const GraphDesc d = sampleFrame({});
    CompiledGraph c = compileDesc(d, false);
    // Forge a plan where albedo and scene-color share bytes while both are alive.
    ResourceId albedo = kInvalidId, scene = kInvalidId;
    for (ResourceId r = 0; r < d.resources.size(); ++r) {
        albedo = d.resources[r].name == "gbuffer-albedo" ? r : albedo;
        scene = d.resources[r].name == "scene-color" ? r : scene;
    }
    c.resources[scene].memoryBlock = c.resources[albedo].memoryBlock;
    c.resources[scene].memoryOffset = c.resources[albedo].memoryOffset;
    c.resources[scene].memorySize = c.resources[albedo].memorySize;
    const std::vector<std::string> problems = checkPlan(d, c);
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
        return p.find("used after another resource took over its memory") != std::string::npos;
    }));
}
