// Google Benchmark of the render graph compiler alone (validate, cull, order, lifetimes,
// barriers, memory plan) on synthetic frame-like graphs. No GPU is involved.
//   glint-graph-bench --benchmark_format=json --benchmark_out=compile.json
#include "synthetic_graph.h"

#include <benchmark/benchmark.h>

namespace {

void BM_CompileGraph(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const glint::graph::RenderGraph graph = glint::bench::syntheticGraph(passes, 4, 42);
    glint::graph::CompiledGraph plan;
    for (auto _ : state) {
        plan = glint::graph::compileGraph(graph.desc(), {}, glint::bench::syntheticRequirements);
        benchmark::DoNotOptimize(plan);
    }
    state.counters["passes"] = static_cast<double>(passes);
    state.counters["resources"] = static_cast<double>(graph.desc().resources.size());
    state.counters["aliasing_saving"] = 1.0 - static_cast<double>(plan.memory.bytesWithAliasing) /
                                                  static_cast<double>(plan.memory.bytesWithoutAliasing);
}

} // namespace

BENCHMARK(BM_CompileGraph)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
