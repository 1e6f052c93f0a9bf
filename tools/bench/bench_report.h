#pragma once
#include "bench_config.h"
#include "bench_runner.h"

#include <string>
#include <vector>

namespace glint::bench {

struct BenchContext {
    std::string device;
    std::string driver;
    std::string scene;
    const BenchOptions* options = nullptr;
};

std::string resultsJson(const BenchContext& context, const std::vector<ConfigResult>& results);
// Medians with [min - max]; every table names device, driver, scene and settings above it.
std::string resultsMarkdown(const BenchContext& context, const std::vector<ConfigResult>& results);

} // namespace glint::bench
