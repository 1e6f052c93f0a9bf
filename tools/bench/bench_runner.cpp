#include "bench_runner.h"

#include "common/formats.h"
#include "common/scene_frame.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/executor.h"
#include "scene/frame_uniforms.h"

#include <algorithm>
#include <cstring>

namespace glint::bench {

Spread spreadOf(std::vector<double> v) {
    if (v.empty())
        return {};
    std::sort(v.begin(), v.end());
    auto at = [&](double q) {
        return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
    };
    return {at(0.5), v.front(), v.back(), at(0.9)};
}

namespace {

// The passes the SSR trace costs: with tile classification its list pass and argument
// reset, at half resolution the upsample; the composite and debug views are not counted.
bool isTracePass(const std::string& name) {
    return name == "ssr" || name == "ssr-classify-tiles" || name == "ssr-tile-arguments-reset" ||
           name == "ssr-upsample";
}

} // namespace

struct BenchRunner::Impl {
    gpu::Context& ctx;
    scene::SceneGpu sceneGpu;
    PipelineKind pipeline;
    const passes::EnvironmentMap* environment;
    passes::SceneFrame sceneFrame{ctx};
    gpu::Buffer uniforms{ctx, sizeof(scene::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         gpu::MemoryUsage::Upload};
    gpu::Buffer statistics{ctx, sizeof(passes::SsrStatistics), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           gpu::MemoryUsage::Readback};
    graph::RenderGraph frameGraph{{1, 1}}; // reset and declared again every frame: keeps its storage

    Impl(gpu::Context& c, const scene::Scene& s, PipelineKind p, const passes::EnvironmentMap* e)
        : ctx(c), sceneGpu(c, s), pipeline(p), environment(e) {}

    void frame(graph::GraphExecutor& executor, gpu::Image& output,
               std::optional<passes::SsrSettings> settings, passes::HiZBuild hizBuild, uint32_t index) {
        graph::RenderGraph& graph = frameGraph;
        graph.reset({output.desc().width, output.desc().height});
        passes::SceneFrameRequest request;
        request.pipeline = pipeline;
        request.hizBuild = hizBuild;
        request.environment = environment;
        request.ssr = settings;
        request.camera = passes::ssrCamera(
            scene::makeFrameUniforms(sceneGpu.scene(), output.desc().width, output.desc().height));
        // Glossy SSR: a static camera whose history carries over (each frame runs the whole
        // temporal and denoise work whatever the camera does).
        request.camera.previousView = request.camera.view;
        request.camera.previousProjection = request.camera.projection;
        request.camera.hasPrevious = index > 0;
        request.camera.frameIndex = index;
        if (settings && settings->instrumented())
            request.ssrStatisticsReadback =
                graph.importBuffer("ssr-statistics-out", statistics, graph::ImportedState::readByHost());
        const auto frameUniforms =
            graph.importBuffer("frame-uniforms", uniforms, graph::ImportedState::hostWritten());
        const auto out = graph.importTexture("output", output, graph::ImportedState::leftForTransferRead());
        sceneFrame.addTo(graph, {.scene = &sceneGpu, .frameUniforms = frameUniforms, .output = out}, request);
        executor.execute(graph);
    }
};

BenchRunner::BenchRunner(gpu::Context& context, const scene::Scene& scene, PipelineKind pipeline,
                         const passes::EnvironmentMap* environment)
    : impl_(std::make_unique<Impl>(context, scene, pipeline, environment)) {}
BenchRunner::~BenchRunner() = default;

ConfigResult BenchRunner::run(const BenchRunner::Config& config, uint32_t warmup, uint32_t frames,
                              bool countSteps) {
    const uint32_t width = config.width, height = config.height;
    ConfigResult result;
    result.width = width;
    result.height = height;
    result.tracer = config.tracer;
    result.maxIterations = config.maxIterations;
    result.workgroupWidth = config.workgroup.first;
    result.workgroupHeight = config.workgroup.second;
    result.hizStartLevel = config.hizStartLevel;
    result.hizBuildKind = config.hizBuild;
    result.glossy = config.glossy;
    result.variant = config.variant;
    const scene::FrameUniforms u = scene::makeFrameUniforms(impl_->sceneGpu.scene(), width, height);
    impl_->uniforms.upload(&u, sizeof(u));
    gpu::Image output(impl_->ctx, {"output", passes::kOutputFormat, width, height, 1, 1,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    std::optional<passes::SsrSettings> settings;
    if (config.tracer) {
        settings = passes::SsrSettings{};
        settings->tracer = *config.tracer;
        settings->maxIterations = config.maxIterations;
        settings->workgroupWidth = config.workgroup.first;
        settings->workgroupHeight = config.workgroup.second;
        settings->hizStartLevel = config.hizStartLevel;
        settings->glossy.enabled = config.glossy;
        config.variant.applyTo(*settings);
        result.settings = *settings;
    }
    graph::GraphExecutor executor(impl_->ctx);
    std::map<std::string, std::vector<double>> perPass;
    std::vector<double> hizTimes, ssrTimes, both, frameTimes, chainTimes;
    for (uint32_t f = 0; f < warmup + frames; ++f) {
        impl_->frame(executor, output, settings, config.hizBuild, f);
        if (f < warmup)
            continue;
        ++result.measuredFrames;
        result.planReusedFrames += executor.planReused();
        double hiz = 0.0, ssr = 0.0, chain = 0.0;
        for (const graph::PassTiming& t : executor.timings()) {
            perPass[t.name].push_back(t.milliseconds);
            if (t.name.rfind("hiz", 0) == 0)
                hiz += t.milliseconds;
            if (isTracePass(t.name))
                ssr += t.milliseconds;
            if (isTracePass(t.name) || t.name == "ssr-temporal" || t.name == "ssr-denoise")
                chain += t.milliseconds;
        }
        chainTimes.push_back(chain);
        hizTimes.push_back(hiz);
        ssrTimes.push_back(ssr);
        both.push_back(hiz + ssr);
        frameTimes.push_back(executor.frameMilliseconds());
    }
    for (auto& [name, values] : perPass)
        result.passes[name] = spreadOf(values);
    result.hizBuild = spreadOf(hizTimes);
    result.ssr = spreadOf(ssrTimes);
    result.ssrWithHiZ = spreadOf(both);
    result.frame = spreadOf(frameTimes);
    result.glossyChain = spreadOf(chainTimes);
    if (settings && countSteps) {
        // Counting in a separate frame, so the atomics never distort the timings above.
        settings->instrument = true;
        impl_->frame(executor, output, settings, config.hizBuild, warmup + frames);
        std::memcpy(&result.steps, impl_->statistics.mapped(), sizeof(result.steps));
        result.stepsCounted = true;
    }
    return result;
}

} // namespace glint::bench
