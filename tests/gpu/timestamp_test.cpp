#include "gpu/gpu_timer.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu_test.h"

using glint::testing::GpuTest;
using namespace glint::gpu;

// lavapipe's timestamps are CPU time: only their order is meaningful in CI.
TEST_F(GpuTest, TimestampRegionsAreOrdered) {
    auto& ctx = context();
    GpuTimer timer(ctx, 4);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        const uint32_t a = timer.begin(cmd, "first");
        timer.end(cmd, a);
        const uint32_t b = timer.begin(cmd, "second");
        timer.end(cmd, b);
    });
    const auto regions = timer.results();
    ASSERT_EQ(regions.size(), 2u);
    EXPECT_EQ(regions[0].name, "first");
    EXPECT_EQ(regions[1].name, "second");
    EXPECT_GT(regions[0].beginTicks, 0u);
    EXPECT_LE(regions[0].beginTicks, regions[0].endTicks);
    EXPECT_LE(regions[0].endTicks, regions[1].beginTicks);
    EXPECT_LE(regions[1].beginTicks, regions[1].endTicks);
    EXPECT_GE(regions[1].milliseconds, 0.0);
}

TEST_F(GpuTest, TimerRefusesMoreRegionsThanItHolds) {
    auto& ctx = context();
    GpuTimer timer(ctx, 1);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        timer.end(cmd, timer.begin(cmd, "only"));
        EXPECT_THROW(timer.begin(cmd, "one too many"), std::exception);
    });
}
