#pragma once
#include "bench_config.h"
#include "bench_runner.h"
#include "ceiling_probe.h"

#include <string>
#include <vector>

namespace glint::bench {

struct BenchContext {
    std::string device;
    std::string driver;
    std::string scene;
    const BenchOptions* options = nullptr;
    const ceiling::CeilingResult* ceiling = nullptr; // with --ceiling
};

// Achieved rates of one configuration, and as fractions of the measured ceiling.
struct Efficiency {
    double traceSamplesPerSecond = 0.0;   // trace steps of the instrumented frame / SSR time
    double fractionOfDivergentPeak = 0.0; // of the divergent-ray peak fetch rate
    double pyramidBytes = 0.0;            // the least traffic of a pyramid: read depth, write each level
    double pyramidBytesPerSecond = 0.0;
    double pyramidFractionOfBandwidth = 0.0;
};
Efficiency efficiencyOf(const ConfigResult& result, const ceiling::CeilingResult* ceiling);

std::string resultsJson(const BenchContext& context, const std::vector<ConfigResult>& results);
// Medians with [min - max]; every table names device, driver, scene and settings above it.
std::string resultsMarkdown(const BenchContext& context, const std::vector<ConfigResult>& results);

} // namespace glint::bench
