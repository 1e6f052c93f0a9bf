// glint-bench's configuration grid (tools/bench/bench_grid.cpp): every combination of the
// option lists in their nesting order, less those that cannot measure anything new (SSR off
// ignores every SSR setting, the linear tracers ignore the Hi-Z ones).
#include "bench_grid.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace glint;

namespace {

std::string label(const bench::BenchRunner::Config& c) {
    return std::string(c.tracer ? passes::tracerName(*c.tracer) : "off") + (c.glossy ? " glossy" : "") + " " +
           std::to_string(c.maxIterations) + " " + std::to_string(c.hizStartLevel);
}

} // namespace

TEST(BenchGrid, SkipsCombinationsThatCannotDiffer) {
    bench::BenchOptions o;
    o.sizes = {{16, 16}};
    o.tracers = {std::nullopt, passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ};
    o.iterations = {10, 20};
    o.hizStartLevels = {1, 2};
    o.glossy = {false, true};
    std::vector<std::string> labels;
    for (const auto& c : bench::benchConfigurations(o))
        labels.push_back(label(c));
    // What glint-bench ran before the grid had a file of its own (same options, same order).
    const std::vector<std::string> expected{"off 10 1",
                                            "linear-v2 10 1",
                                            "linear-v2 glossy 10 1",
                                            "linear-v2 20 1",
                                            "linear-v2 glossy 20 1",
                                            "hiz 10 1",
                                            "hiz glossy 10 1",
                                            "hiz 10 2",
                                            "hiz glossy 10 2",
                                            "hiz 20 1",
                                            "hiz glossy 20 1",
                                            "hiz 20 2",
                                            "hiz glossy 20 2"};
    EXPECT_EQ(labels, expected);
}

TEST(BenchGrid, EveryListValueIsUsedOnce) {
    bench::BenchOptions o;
    o.sizes = {{16, 16}, {32, 8}};
    o.tracers = {passes::SsrTracer::HiZ};
    o.hizBuilds = {passes::HiZBuild::SingleDispatch, passes::HiZBuild::PerLevel};
    const auto configs = bench::benchConfigurations(o);
    ASSERT_EQ(configs.size(), 4u);
    EXPECT_EQ(configs[0].width, 16u);
    EXPECT_EQ(configs[1].hizBuild, passes::HiZBuild::PerLevel);
    EXPECT_EQ(configs[2].width, 32u);
    EXPECT_EQ(configs[3].height, 8u);
}
