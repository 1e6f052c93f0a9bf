// Issue 13 reference measurement: the same synthetic frame as glint's graph benchmark
// (tools/bench/synthetic_graph.cpp), declared into and compiled by a light peer frame graph,
// skaarj1989/FrameGraph, to see whether the peer's time per pass grows from 1000 to 10,000
// passes the way glint's does on the same machine. Not part of glint's build: the peer's
// headers and sources come from a path given at build time (README.md next to this file):
//   g++ -std=c++17 -O3 -DNDEBUG -I$FG/include -c $FG/src/GraphvizWriter.cpp
//   g++ -std=c++20 -O3 -DNDEBUG -I$FG/include peer_bench.cpp $FG/src/FrameGraph.cpp
//       $FG/src/PassNode.cpp GraphvizWriter.o -lbenchmark -lpthread -o peer-bench
// (the peer's graphviz writer, unused here, needs <format> in C++20, which gcc 12 lacks).
// The peer is used the way its README shows: a fresh FrameGraph every frame, every pass
// declared through addCallbackPass (create / read / write in the setup lambda), then
// compile() (reference counts, culling, first and last user of each resource). Nothing is
// executed: execute() would only call the empty pass lambdas and resource hooks.
#include "fg/FrameGraph.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace peerbench {

// A virtual texture for the peer: its descriptor carries what glint's synthetic texture has
// (a format index and a scale of the frame size); create/destroy are never called (no execute).
struct Texture {
    struct Desc {
        uint32_t format = 0;
        float scale = 1.0f;
    };
    void create(const Desc&, void*) {}
    void destroy(const Desc&, void*) {}
};

// Access flags, so the peer's declarations say what glint's do (sampled read, color
// attachment or storage write); the peer's compile ignores them.
enum Access : uint32_t { kSampled = 1, kColorAttachment = 2, kStorageWrite = 4 };

// The shape of glint's SyntheticFrame, drawn from the same random numbers in the same order
// (graphics? writes, scale, each write's format, read count, each read's pick), so pass p
// here reads and writes the textures glint's pass p does.
class Frame {
public:
    Frame(uint32_t passCount, uint32_t fanIn, uint32_t seed) {
        std::mt19937 rng(seed);
        const float scales[] = {1.0f, 0.5f, 0.25f};
        std::vector<uint32_t> recent;
        for (uint32_t p = 0; p < passCount; ++p) {
            Pass pass;
            pass.name = "pass" + std::to_string(p);
            pass.last = p + 1 == passCount;
            pass.graphics = rng() % 8 == 0;
            const uint32_t writes = 1 + rng() % 2;
            const float scale = scales[rng() % 3];
            pass.firstWrite = static_cast<uint32_t>(textures_.size());
            for (uint32_t w = 0; w < writes && !pass.last; ++w)
                textures_.push_back({"t" + std::to_string(p) + "_" + std::to_string(w),
                                     {static_cast<uint32_t>(rng() % 3), scale}});
            pass.writeCount = static_cast<uint32_t>(textures_.size()) - pass.firstWrite;
            pass.firstRead = static_cast<uint32_t>(reads_.size());
            const uint32_t reads = recent.empty() ? 0 : 1 + rng() % fanIn;
            std::vector<uint32_t> used;
            for (uint32_t r = 0; r < reads; ++r) {
                const uint32_t window = std::min<uint32_t>(16, static_cast<uint32_t>(recent.size()));
                const uint32_t pick = static_cast<uint32_t>(recent.size()) - 1 - rng() % window;
                if (std::find(used.begin(), used.end(), pick) == used.end()) {
                    used.push_back(pick);
                    reads_.push_back(recent[pick]);
                }
            }
            pass.readCount = static_cast<uint32_t>(reads_.size()) - pass.firstRead;
            for (uint32_t w = 0; w < pass.writeCount; ++w)
                recent.push_back(pass.firstWrite + w);
            passes_.push_back(std::move(pass));
        }
        handles_.resize(textures_.size());
    }

    uint32_t passCount() const { return static_cast<uint32_t>(passes_.size()); }
    uint32_t textureCount() const { return static_cast<uint32_t>(textures_.size()); }
    uint32_t readCount() const { return static_cast<uint32_t>(reads_.size()); }

    // Declares the frame into a fresh FrameGraph, the peer's per-frame setup.
    void declare(FrameGraph& fg) const {
        // Nodes: one per texture, one for the import and one for its written version.
        fg.reserve(passCount(), textureCount() + 2);
        FrameGraphResource output = fg.import <Texture>("output", {0, 1.0f}, Texture{});
        for (const Pass& pass : passes_) {
            fg.addCallbackPass(
                pass.name,
                [&](FrameGraph::Builder& b, FrameGraph::NoData&) {
                    for (uint32_t r = pass.firstRead; r < pass.firstRead + pass.readCount; ++r)
                        b.read(handles_[reads_[r]], kSampled);
                    const uint32_t access = pass.graphics ? kColorAttachment : kStorageWrite;
                    for (uint32_t w = pass.firstWrite; w < pass.firstWrite + pass.writeCount; ++w)
                        handles_[w] =
                            b.write(b.create<Texture>(textures_[w].name, textures_[w].desc), access);
                    if (pass.last)
                        output = b.write(output, kStorageWrite); // imported: a side effect, never culled
                },
                [](const FrameGraph::NoData&, FrameGraphPassResources&, void*) {});
        }
    }

private:
    struct TextureDecl {
        std::string name;
        Texture::Desc desc;
    };
    struct Pass {
        std::string name;
        bool graphics = false;
        uint32_t firstWrite = 0, writeCount = 0;
        uint32_t firstRead = 0, readCount = 0;
        bool last = false;
    };
    std::vector<TextureDecl> textures_;
    std::vector<uint32_t> reads_;
    std::vector<Pass> passes_;
    mutable std::vector<FrameGraphResource> handles_;
};

// Out of line so that callgrind reports each step of a frame by itself.
[[gnu::noinline]] std::unique_ptr<FrameGraph> declareFrame(const Frame& frame) {
    auto fg = std::make_unique<FrameGraph>();
    frame.declare(*fg);
    return fg;
}
[[gnu::noinline]] void compileFrame(FrameGraph& fg) {
    fg.compile();
}
[[gnu::noinline]] void destroyFrame(std::unique_ptr<FrameGraph>& fg) {
    fg.reset();
}

// Counts what the peer's compile decided, through its own debug-output hook (the only public
// view of its nodes): passes kept (reference count > 0 or a side effect) and culled.
struct CullCounter {
    uint32_t kept = 0, culled = 0;
    void operator()(const PassNode& pass, const std::vector<ResourceNode>&) {
        ++(pass.canExecute() ? kept : culled);
    }
    void operator()(const ResourceNode&, const ResourceEntry&, const std::vector<PassNode>&) {}
    void flush(std::ostream&) {}
};

void describe(benchmark::State& state, const Frame& frame) {
    state.counters["passes"] = frame.passCount();
    state.counters["textures"] = frame.textureCount();
    state.counters["reads"] = frame.readCount();
    std::unique_ptr<FrameGraph> fg = declareFrame(frame);
    fg->compile();
    CullCounter count;
    std::ostringstream unused; // the counter writes nothing
    fg->debugOutput(unused, count);
    state.counters["passes_kept"] = count.kept;
}

// A fresh FrameGraph declared and destroyed: the peer's per-frame setup.
void BM_PeerSetup(benchmark::State& state) {
    const Frame frame(static_cast<uint32_t>(state.range(0)), 4, 42);
    for (auto _ : state) {
        std::unique_ptr<FrameGraph> fg = declareFrame(frame);
        benchmark::DoNotOptimize(fg.get());
        destroyFrame(fg);
    }
    describe(state, frame);
}

// What a frame pays in all: a fresh FrameGraph declared, compiled and destroyed.
void BM_PeerSetupAndCompile(benchmark::State& state) {
    const Frame frame(static_cast<uint32_t>(state.range(0)), 4, 42);
    for (auto _ : state) {
        std::unique_ptr<FrameGraph> fg = declareFrame(frame);
        compileFrame(*fg);
        benchmark::DoNotOptimize(fg.get());
        destroyFrame(fg);
    }
    describe(state, frame);
}

// BM_PeerSetupAndCompile over eight frames of the same size (seeds 42 to 49), one after the
// other, as glint's BM_SetupAndCompileRotating: no frame repeats back to back, so the branch
// predictor cannot learn one frame's data-dependent branches.
void BM_PeerSetupAndCompileRotating(benchmark::State& state) {
    const auto passes = static_cast<uint32_t>(state.range(0));
    std::vector<Frame> frames;
    for (uint32_t i = 0; i < 8; ++i)
        frames.emplace_back(passes, 4, 42 + i);
    uint32_t next = 0;
    for (auto _ : state) {
        const Frame& frame = frames[next];
        next = (next + 1) % frames.size();
        std::unique_ptr<FrameGraph> fg = declareFrame(frame);
        compileFrame(*fg);
        benchmark::DoNotOptimize(fg.get());
        destroyFrame(fg);
    }
    describe(state, frames[0]);
}

// Writes 32 MB (more than the L3), so the next compile finds nothing of its graph in cache.
void flushCaches() {
    static std::vector<uint64_t> big(32u << 17);
    for (std::size_t i = 0; i < big.size(); i += 8)
        big[i] += i;
    benchmark::DoNotOptimize(big.data());
}

// compile() alone. The peer's compile is not repeatable (it adds to the resources'
// reference counts, which only declaration zeroes), so every iteration declares a fresh
// graph outside the timing, then, with `flush`, flushes the caches, then times compile().
void compileOnly(benchmark::State& state, bool flush) {
    const Frame frame(static_cast<uint32_t>(state.range(0)), 4, 42);
    std::unique_ptr<FrameGraph> fg;
    for (auto _ : state) {
        state.PauseTiming();
        destroyFrame(fg);
        fg = declareFrame(frame);
        if (flush)
            flushCaches();
        state.ResumeTiming();
        compileFrame(*fg);
        benchmark::DoNotOptimize(fg.get());
    }
    describe(state, frame);
}
// execute() alone, on a declared and compiled graph (both outside the timing), with the empty
// pass lambdas and resource hooks: what the peer's executor adds by itself. Reported apart:
// it is not part of the compile that glint's benchmarks time. Its loop over every resource
// after every pass (to find those whose last user it was) grows with passes x resources.
void BM_PeerExecute(benchmark::State& state) {
    const Frame frame(static_cast<uint32_t>(state.range(0)), 4, 42);
    std::unique_ptr<FrameGraph> fg;
    for (auto _ : state) {
        state.PauseTiming();
        destroyFrame(fg);
        fg = declareFrame(frame);
        compileFrame(*fg);
        state.ResumeTiming();
        fg->execute();
        benchmark::DoNotOptimize(fg.get());
    }
    describe(state, frame);
}

void BM_PeerCompile(benchmark::State& state) {
    compileOnly(state, false);
}
void BM_PeerCompileAfterCacheFlush(benchmark::State& state) {
    compileOnly(state, true);
}

BENCHMARK(BM_PeerSetup)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerSetupAndCompile)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerSetupAndCompileRotating)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
// Fixed iteration counts: Google Benchmark sizes a run by its timed part only, and the
// untimed declaration (and flush) of every iteration would make these run for minutes.
BENCHMARK(BM_PeerCompile)->Arg(100)->Iterations(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerCompile)->Arg(1000)->Iterations(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerCompile)->Arg(10000)->Iterations(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerCompileAfterCacheFlush)->Arg(1000)->Iterations(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerCompileAfterCacheFlush)->Arg(10000)->Iterations(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerExecute)->Arg(1000)->Iterations(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerExecute)->Arg(10000)->Iterations(5)->Unit(benchmark::kMicrosecond);

// `--profile-frames N [--profile-passes P]`: N frames of the P-pass frame (the random
// generator started at 42), each declared, compiled and destroyed, without Google
// Benchmark's changing iteration counts. Two runs of different N under callgrind give the
// steady-state cost of one frame.
int profileFrames(uint32_t frames, uint32_t passes) {
    const Frame frame(passes, 4, 42);
    for (uint32_t f = 0; f < frames; ++f) {
        std::unique_ptr<FrameGraph> fg = declareFrame(frame);
        compileFrame(*fg);
        benchmark::DoNotOptimize(fg.get());
        destroyFrame(fg);
    }
    return 0;
}

// Reads and removes `--name VALUE` from argv; false when absent, `bad` when malformed.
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

} // namespace peerbench

int main(int argc, char** argv) {
    uint32_t frames = 0, passes = 1000;
    bool bad = false;
    const bool profile = peerbench::takeFlag(argc, argv, "--profile-frames", frames, bad);
    const bool sized = peerbench::takeFlag(argc, argv, "--profile-passes", passes, bad);
    if (bad || (sized && !profile) || (profile && argc > 1)) {
        std::fprintf(stderr, "peer-bench: --profile-frames N (N >= 1) [--profile-passes P (P >= 1)]\n");
        return 2;
    }
    if (profile)
        return peerbench::profileFrames(frames, passes);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
