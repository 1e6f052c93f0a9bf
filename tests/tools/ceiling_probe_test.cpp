// glint-ceiling's probe on lavapipe: its passes run (none culled: every configuration gets
// a time), the peaks are the best of their configurations and the bandwidth counts a read
// and a write per pixel. Durations themselves are CPU time here and not asserted.
#include "ceiling_probe.h"
#include "gpu_test.h"

#include <algorithm>

using glint::testing::GpuTest;
using namespace glint;

TEST_F(GpuTest, CeilingProbeMeasuresEveryConfiguration) {
    ceiling::CeilingOptions options;
    options.width = 96;
    options.height = 64;
    options.steps = 8;
    options.frames = 2;
    options.workgroups = {{8, 8}, {16, 4}};
    const ceiling::CeilingResult r = ceiling::measureCeiling(context(), options);
    ASSERT_EQ(r.rates.size(), 4u);
    double coherent = 0, divergent = 0;
    for (const auto& rate : r.rates) {
        EXPECT_GT(rate.milliseconds, 0.0) << rate.workgroup.first << "x" << rate.workgroup.second;
        EXPECT_NEAR(rate.fetchesPerSecond * rate.milliseconds * 1e-3, 96.0 * 64 * 8, 1e-3);
        (rate.divergent ? divergent : coherent) =
            std::max(rate.divergent ? divergent : coherent, rate.fetchesPerSecond);
    }
    EXPECT_EQ(r.peakCoherentFetchesPerSecond, coherent);
    EXPECT_EQ(r.peakDivergentFetchesPerSecond, divergent);
    EXPECT_EQ(r.streamBytes, 2.0 * 16 * 96 * 64);
    EXPECT_GT(r.bandwidthBytesPerSecond, 0.0);
    EXPECT_NE(ceiling::ceilingJson(r).find("peak_divergent_fetches_per_second"), std::string::npos);
}
