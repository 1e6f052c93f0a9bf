// Google Benchmark of the render graph compiler alone (validate, cull, order, lifetimes,
// barriers, memory plan) on synthetic frame-like graphs of 10 to 10,000 passes. No GPU.
//   glint-graph-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters per compile: heap allocations and bytes (this binary counts every operator new,
// counting_allocator.cpp), retired instructions where perf counters are readable
// (instructions_available = 0 where they are not), and each phase's min / median time.
#include "counting_allocator.h"
#include "exit_codes.h"
#include "graph/detail/executor_checks.h"
#include "graph/detail/plan_snapshot.h"
#include "graph/frame_slot.h"
#include "instruction_counter.h"
#include "synthetic_graph.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>
#include <vector>

namespace {

using namespace glint;

struct PerCompile {
    bench::AllocationCount start = bench::allocationsSoFar();
    uint64_t instructionsStart = 0;
    void report(benchmark::State& state, const bench::InstructionCounter& counter) const {
        const bench::AllocationCount end = bench::allocationsSoFar();
        const auto n = static_cast<double>(state.iterations());
        state.counters["allocs_per_compile"] = static_cast<double>(end.allocations - start.allocations) / n;
        state.counters["bytes_per_compile"] = static_cast<double>(end.bytes - start.bytes) / n;
        state.counters["instructions_available"] = counter.available() ? 1 : 0;
        if (counter.available())
            state.counters["instructions_per_compile"] =
                static_cast<double>(counter.read() - instructionsStart) / n;
    }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void describe(benchmark::State& state, const graph::RenderGraph& g, uint32_t passes) {
    state.counters["passes"] = passes;
    state.counters["resources"] = static_cast<double>(g.desc().resources.size());
}

// Steady state: one GraphCompiler and one CompiledGraph, reused frame after frame on the
// same graph (what GraphExecutor does when the declarations change but the shape does not).
void BM_Compile(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const graph::RenderGraph g = bench::syntheticGraph(passes, 4, 42);
    graph::GraphCompiler compiler;
    compiler.timePhases = true;
    graph::CompiledGraph plan;
    compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan); // the first frame sizes everything
    std::vector<double> phases[6];
    for (auto& p : phases)
        p.reserve(1 << 16);
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    for (auto _ : state) {
        compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
        benchmark::DoNotOptimize(plan);
        const graph::CompilePhaseTimes& t = compiler.phaseTimes();
        const double values[6] = {t.validate, t.cull, t.order, t.lifetimes, t.barriers, t.memory};
        for (int i = 0; i < 6; ++i)
            if (phases[i].size() < phases[i].capacity()) // never reallocates inside the count
                phases[i].push_back(values[i]);
    }
    count.report(state, counter);
    describe(state, g, passes);
    const char* names[6] = {"validate", "cull", "order", "lifetimes", "barriers", "memory"};
    for (int i = 0; i < 6; ++i) {
        state.counters[std::string(names[i]) + "_min_us"] =
            *std::min_element(phases[i].begin(), phases[i].end());
        state.counters[std::string(names[i]) + "_median_us"] = median(phases[i]);
    }
    state.counters["aliasing_saving"] = 1.0 - static_cast<double>(plan.memory.bytesWithAliasing) /
                                                  static_cast<double>(plan.memory.bytesWithoutAliasing);
}

// Declaring the frame alone: RenderGraph::reset and every createTexture / addPass /
// PassBuilder call of the frame code, on a graph reused from the last frame.
void BM_Setup(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const bench::SyntheticFrame frame(passes, 4, 42);
    graph::RenderGraph g({1920, 1080});
    frame.declare(g); // the first two frames size everything (the second, the spares)
    frame.declare(g);
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    for (auto _ : state) {
        frame.declare(g);
        benchmark::DoNotOptimize(g);
    }
    count.report(state, counter);
    describe(state, g, passes);
}

// What a frame pays in all when its graph changed: declaring it (RenderGraph, as an
// engine's frame code does) and compiling it with the reused compiler.
void BM_SetupAndCompile(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const bench::SyntheticFrame frame(passes, 4, 42);
    graph::RenderGraph g({1920, 1080});
    graph::GraphCompiler compiler;
    graph::CompiledGraph plan;
    for (int warm = 0; warm < 2; ++warm) { // the second frame sizes the spares
        frame.declare(g);
        compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
    }
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    for (auto _ : state) {
        frame.declare(g);
        compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
        benchmark::DoNotOptimize(plan);
    }
    count.report(state, counter);
    describe(state, g, passes);
}

// The old path: compileGraph() with fresh storage every time.
void BM_FreshCompile(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const graph::RenderGraph g = bench::syntheticGraph(passes, 4, 42);
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    for (auto _ : state) {
        graph::CompiledGraph plan = graph::compileGraph(g.desc(), {}, bench::syntheticRequirements);
        benchmark::DoNotOptimize(plan);
    }
    count.report(state, counter);
    describe(state, g, passes);
}

// A frame whose declarations equal the last compiled frame's: everything GraphExecutor
// does between "declarations done" and "ready to record" when it reuses the plan. The
// exact comparison with the saved declarations, the check that every import has a Vulkan
// object, and the binding of the imports into the slot's table of physical resources (the
// transients' entries stay from the frame that prepared them); what is left out is the
// O(1) slot test (a generation number) and recording. The synthetic graph's one import is
// declared by shape only, so the check finds it unbound (the executor would throw there);
// the work is the same.
void BM_PlanReuse(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const graph::RenderGraph g = bench::syntheticGraph(passes, 4, 42);
    graph::PlanSnapshot last;
    last.save(g.desc(), {});
    std::vector<graph::PhysicalResource> physical(g.desc().resources.size());
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    uint64_t reused = 0, unbound = 0;
    for (auto _ : state) {
        reused += last.matches(g.desc(), {});
        unbound += graph::firstUnboundImport(g, last.imports()) != graph::kInvalidId;
        graph::bindImports(g, last.imports(), physical);
        benchmark::DoNotOptimize(reused);
        benchmark::DoNotOptimize(physical.data());
    }
    count.report(state, counter);
    describe(state, g, passes);
    const auto n = static_cast<double>(state.iterations());
    state.counters["reused"] = static_cast<double>(reused) / n;
    state.counters["imports"] = static_cast<double>(last.imports().size());
    state.counters["unbound_imports"] = static_cast<double>(unbound) / n;
}

// What a frame that compiles adds for the next frame's reuse test: saving its declarations.
void BM_PlanSave(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const graph::RenderGraph g = bench::syntheticGraph(passes, 4, 42);
    graph::PlanSnapshot last;
    last.save(g.desc(), {}); // the first frame sizes the copy
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    for (auto _ : state) {
        last.save(g.desc(), {});
        benchmark::DoNotOptimize(last);
    }
    count.report(state, counter);
    describe(state, g, passes);
}

// BM_SetupAndCompile over eight different frames of the same size (seeds 42 to 49), one
// after the other, each with its own graph, compiler and plan. One frame repeated is the
// best case: at 1000 passes the branch predictor learns every data-dependent branch of
// the frame and its working set stays in the core's cache. An engine does other work
// between two compiles, so its compile starts with neither; this figure is closer to that.
void BM_SetupAndCompileRotating(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    constexpr uint32_t kFrames = 8;
    struct Frame {
        bench::SyntheticFrame frame;
        graph::RenderGraph graph{{1920, 1080}};
        graph::GraphCompiler compiler;
        graph::CompiledGraph plan;
    };
    std::vector<std::unique_ptr<Frame>> frames;
    for (uint32_t i = 0; i < kFrames; ++i) {
        frames.push_back(std::make_unique<Frame>(Frame{bench::SyntheticFrame(passes, 4, 42 + i)}));
        for (int warm = 0; warm < 2; ++warm) {
            frames[i]->frame.declare(frames[i]->graph);
            frames[i]->compiler.compile(frames[i]->graph.desc(), {}, bench::syntheticRequirements,
                                        frames[i]->plan);
        }
    }
    const bench::InstructionCounter counter;
    PerCompile count;
    count.instructionsStart = counter.read();
    uint32_t next = 0;
    for (auto _ : state) {
        Frame& f = *frames[next];
        next = (next + 1) % kFrames;
        f.frame.declare(f.graph);
        f.compiler.compile(f.graph.desc(), {}, bench::syntheticRequirements, f.plan);
        benchmark::DoNotOptimize(f.plan);
    }
    count.report(state, counter);
    describe(state, frames[0]->graph, passes);
}

// What the rotating benchmark's extra cost is made of, at one frame repeated: before each
// compile (outside the timing), either the caches are flushed (32 MB written, more than
// the L3) or the branch predictor's history is scrambled (a million unpredictable branches
// over a 4 KB table, which leaves the caches as they were but the compile's branch
// history gone). Compare with BM_Compile (both warm) and BM_SetupAndCompileRotating.
enum class Disturbance { Caches, BranchHistory };

void disturb(Disturbance what) {
    static std::vector<uint64_t> big(32u << 17); // 32 MB
    static std::vector<uint8_t> coins(4u << 10); // 4 KB: a sixteenth of the L1
    static uint64_t sink = 0;
    if (what == Disturbance::Caches) {
        for (std::size_t i = 0; i < big.size(); i += 8)
            big[i] += i;
        sink += big[big.size() / 2];
        return;
    }
    if (coins[0] == 0) {
        uint64_t x = 88172645463325252ull;
        for (uint8_t& c : coins) {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            c = static_cast<uint8_t>(x | 1); // never 0, so filled once
        }
    }
    uint64_t acc = 0;
    for (uint32_t round = 0; round < 256; ++round)
        for (std::size_t i = 0; i < coins.size(); ++i) {
            const uint8_t c = coins[i];
            if (c & (1u << (round % 8))) // taken half the time, at random
                acc += c;
            else
                acc ^= i;
            benchmark::DoNotOptimize(acc);
        }
    sink += acc;
    benchmark::DoNotOptimize(sink);
}

void compileDisturbed(benchmark::State& state, Disturbance what) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    const graph::RenderGraph g = bench::syntheticGraph(passes, 4, 42);
    graph::GraphCompiler compiler;
    graph::CompiledGraph plan;
    compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
    for (auto _ : state) {
        state.PauseTiming();
        disturb(what);
        state.ResumeTiming();
        compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
        benchmark::DoNotOptimize(plan);
    }
    describe(state, g, passes);
}

void BM_CompileAfterCacheFlush(benchmark::State& state) {
    compileDisturbed(state, Disturbance::Caches);
}
void BM_CompileAfterBranchScramble(benchmark::State& state) {
    compileDisturbed(state, Disturbance::BranchHistory);
}

} // namespace

BENCHMARK(BM_Compile)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Setup)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SetupAndCompile)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SetupAndCompileRotating)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompileAfterCacheFlush)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompileAfterBranchScramble)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FreshCompile)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanReuse)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanSave)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
namespace {

// Profile mode for callgrind or perf, without Google Benchmark's changing iteration counts:
// `--profile-frames N [--profile-passes P]` declares and compiles the P-pass frame (default
// 1000) N times on reused storage, saving each frame's declarations as a compiling frame
// does and then running the reuse test a reused frame runs (PlanSnapshot::matches,
// firstUnboundImport, bindImports) on the same declarations. Two runs of different N give the steady-state
// cost per frame of each phase (scripts/graph-instructions.sh does that).
int profileFrames(uint32_t frames, uint32_t passes) {
    const bench::SyntheticFrame frame(passes, 4, 42);
    graph::RenderGraph g({1920, 1080});
    graph::GraphCompiler compiler;
    graph::CompiledGraph plan;
    graph::PlanSnapshot last;
    std::vector<graph::PhysicalResource> physical;
    uint64_t reused = 0;
    for (uint32_t f = 0; f < frames; ++f) {
        frame.declare(g);
        compiler.compile(g.desc(), {}, bench::syntheticRequirements, plan);
        last.save(g.desc(), {});
        physical.resize(g.desc().resources.size());
        reused += last.matches(g.desc(), {});
        reused += graph::firstUnboundImport(g, last.imports()) != graph::kInvalidId;
        graph::bindImports(g, last.imports(), physical);
        benchmark::DoNotOptimize(plan);
        benchmark::DoNotOptimize(physical.data());
    }
    benchmark::DoNotOptimize(reused);
    return glint::cli::kExitOk;
}

// Reads and removes `--name VALUE` from argv; false (and `value` untouched) when absent.
bool takeFlag(int& argc, char** argv, const char* name, uint32_t& value, bool& bad) {
    for (int i = 1; i < argc; ++i) {
        if (std::string_view(argv[i]) != name)
            continue;
        char* end = nullptr;
        const unsigned long v = i + 1 < argc ? std::strtoul(argv[i + 1], &end, 10) : 0;
        if (i + 1 >= argc || *end != '\0' || v == 0 || v > 1000000) {
            bad = true;
            return false;
        }
        value = static_cast<uint32_t>(v);
        std::copy(argv + i + 2, argv + argc, argv + i);
        argc -= 2;
        return true;
    }
    return false;
}

} // namespace

// BENCHMARK_MAIN() without its exit code 1 for an unknown flag: every glint tool exits 2 on a
// usage error, before any work (README, "exit codes").
int main(int argc, char** argv) {
    uint32_t frames = 0, passes = 1000;
    bool bad = false;
    const bool profile = takeFlag(argc, argv, "--profile-frames", frames, bad);
    const bool sized = takeFlag(argc, argv, "--profile-passes", passes, bad);
    if (bad || (sized && !profile) || (profile && argc > 1)) {
        std::fprintf(stderr,
                     "glint-graph-bench: --profile-frames N (N >= 1) [--profile-passes P (P >= 1)]\n");
        return glint::cli::kExitUsage;
    }
    if (profile)
        return profileFrames(frames, passes);
    benchmark::Initialize(&argc, argv); // --help prints Google Benchmark's flags and exits 0
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return glint::cli::kExitUsage;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return glint::cli::kExitOk;
}
