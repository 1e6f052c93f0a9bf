#pragma once
// The configurations glint-bench runs: every combination of BenchOptions' lists (size x
// tracer x iteration cap x workgroup x Hi-Z start level x Hi-Z build x variant x glossy),
// in that nesting order, less the combinations that cannot measure anything new.
#include "bench_config.h"
#include "bench_runner.h"

#include <vector>

namespace glint::bench {

std::vector<BenchRunner::Config> benchConfigurations(const BenchOptions& options);

} // namespace glint::bench
