#pragma once
// Renders one configuration for warm-up + N frames and collects GPU times per pass.
#include "bench_config.h"
#include "gpu/context.h"
#include "scene/scene_gpu.h"
#include "ssr/ssr_pass.h"

#include <map>
#include <memory>

namespace glint::bench {

struct Spread {
    double median = 0, min = 0, max = 0, p90 = 0;
};
Spread spreadOf(std::vector<double> values);

struct ConfigResult {
    uint32_t width = 0, height = 0;
    std::optional<passes::SsrTracer> tracer;
    int maxIterations = 0;
    uint32_t workgroupWidth = 8, workgroupHeight = 16;
    int hizStartLevel = 2;
    passes::HiZBuild hizBuildKind = passes::HiZBuild::SingleDispatch;
    bool glossy = false;
    SsrVariant variant;
    passes::SsrSettings settings;         // what the SSR pass ran with (SSR on)
    std::map<std::string, Spread> passes; // by pass name
    Spread hizBuild;                      // all hiz-mip passes
    Spread ssr;                           // the trace: tile classification + ssr + upsample passes
    Spread ssrWithHiZ;                    // Hi-Z build + SSR
    Spread glossyChain;                   // glossy: trace + temporal + denoise (the ssr pass alone otherwise)
    Spread frame;                         // whole frame
    passes::SsrStatistics steps;          // from the instrumented frame
    bool stepsCounted = false;
    // Measured frames whose declarations equalled the frame before (GraphExecutor::planReused):
    // nothing was compiled for them.
    uint32_t planReusedFrames = 0;
    uint32_t measuredFrames = 0;
};

class BenchRunner {
public:
    // `environment`: nullptr for the procedural sky; it must outlive the runner.
    BenchRunner(gpu::Context& context, const scene::Scene& scene, PipelineKind pipeline,
                const passes::EnvironmentMap* environment = nullptr);
    ~BenchRunner();
    struct Config {
        uint32_t width = 0, height = 0;
        std::optional<passes::SsrTracer> tracer; // nullopt: SSR off
        int maxIterations = 2000;
        std::pair<uint32_t, uint32_t> workgroup{8, 16};
        int hizStartLevel = 2;
        passes::HiZBuild hizBuild = passes::HiZBuild::SingleDispatch;
        bool glossy = false;
        SsrVariant variant;
    };
    ConfigResult run(const Config& config, uint32_t warmup, uint32_t frames, bool countSteps);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace glint::bench
