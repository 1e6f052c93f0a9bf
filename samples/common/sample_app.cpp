#include "sample_app.h"

#include "common/formats.h"
#include "common/scene_frame.h"
#include "core/error.h"
#include "exit_codes.h"
#include "gpu/readback.h"
#include "graph/graph_export.h"
#include "io/image_convert.h"
#include "run_outcome.h"
#include "scene/builtin_scenes.h"
#include "scene/frame_uniforms.h"
#include "scene/gltf_loader.h"
#include "ssr/ssr_pass.h"

#include <chrono>
#include <cstdio>
#include <cstring>

namespace glint::samples {

SampleApp::SampleApp(const SampleOptions& options) : options_(options) {
    gpu::ContextOptions contextOptions;
    contextOptions.deviceFilter = options.device;
    context_ = std::make_unique<gpu::Context>(contextOptions);
    scene::Scene scene =
        options.scene == "temple"
            ? scene::makeTempleScene()
            : scene::loadGltf(options.scene, {options.reflectiveMetallic, options.reflectiveRoughness});

    if (options.camera)
        placeCamera(scene, *options.camera);
    scene_ = std::make_unique<scene::SceneGpu>(*context_, scene);
    if (!options.environment.empty()) {
        const auto start = std::chrono::steady_clock::now();
        environment_ = passes::EnvironmentMap::load(*context_, options.environment);
        environmentMilliseconds_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    uniforms_ = std::make_unique<gpu::Buffer>(*context_, sizeof(scene::FrameUniforms),
                                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::Upload);
    output_ = std::make_unique<gpu::Image>(
        *context_, gpu::ImageDesc{"output", passes::kOutputFormat, options.width, options.height, 1, 1,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    if (options.compare)
        comparison_ = std::make_unique<gpu::Image>(
            *context_,
            gpu::ImageDesc{"comparison", passes::kOutputFormat, options.width, options.height, 1, 1,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const bool instrumented = options.ssr && options.ssr->instrumented();
    if (instrumented)
        statistics_ =
            std::make_unique<gpu::Buffer>(*context_, sizeof(passes::SsrStatistics),
                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback);
    executor_ = std::make_unique<graph::GraphExecutor>(*context_);
}

void SampleApp::run(passes::PipelineKind pipeline) {
    const passes::SceneFrame sceneFrame(*context_);
    passes::SceneFrameRequest request;
    request.pipeline = pipeline;
    request.ssr = options_.ssr;
    request.environment = environment_.get();
    graph::ExecuteOptions executeOptions;
    executeOptions.aliasing = !options_.noAliasing;
    std::unique_ptr<graph::RenderGraph> last;
    scene::Scene moving = scene_->scene();
    scene::FrameUniforms previous{};
    for (uint32_t frame = 0; frame < options_.frames; ++frame) {
        moving.camera = cameraOnPath(scene_->scene().camera, options_.cameraPath, frame);
        const scene::FrameUniforms uniforms =
            scene::makeFrameUniforms(moving, options_.width, options_.height);
        uniforms_->upload(&uniforms, sizeof(uniforms)); // the previous frame has completed
        auto graph = std::make_unique<graph::RenderGraph>(graph::Extent{options_.width, options_.height});
        // SSR's camera in the pass library's own terms, from this frame's uniforms and the
        // previous frame's (glossy SSR's temporal accumulation reprojects with them).
        request.camera = ssrCameraOf(uniforms, frame > 0 ? previous : uniforms, frame);
        passes::SceneFrame::Inputs inputs{
            .scene = scene_.get(),
            .frameUniforms =
                graph->importBuffer("frame-uniforms", *uniforms_, graph::ImportedState::hostWritten()),
            .output = graph->importTexture("output", *output_, graph::ImportedState::leftForTransferRead())};
        if (statistics_)
            request.ssrStatisticsReadback =
                graph->importBuffer("ssr-statistics-out", *statistics_, graph::ImportedState::readByHost());
        if (comparison_)
            inputs.comparison =
                graph->importTexture("comparison", *comparison_, graph::ImportedState::leftForTransferRead());
        sceneFrame.addTo(*graph, inputs, request);
        executor_->execute(*graph, executeOptions);
        last = std::move(graph);
        previous = uniforms;
    }
    const graph::CompiledGraph& plan = executor_->plan();
    auto read = [&](const gpu::Image& image) {
        return io::toRgba8(gpu::readImage(*context_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                          VK_ACCESS_2_TRANSFER_READ_BIT));
    };
    io::Rgba8Image image = read(*output_);
    if (comparison_)
        image = io::sideBySide(image, read(*comparison_));
    io::writePng(options_.out, image);
    if (!options_.dot.empty())
        graph::writeTextFile(options_.dot, graph::exportDot(last->desc(), plan));
    if (!options_.json.empty())
        graph::writeTextFile(options_.json, graph::exportJson(last->desc(), plan));

    std::printf("device: %s (%s)\n", context_->deviceName().c_str(), context_->driverDescription().c_str());
    std::printf("scene: %s, %ux%u, %u frame(s)\n", scene_->scene().name.c_str(), options_.width,
                options_.height, options_.frames);
    if (environment_)
        std::printf("environment: %s (%ux%u), read, uploaded and pre-filtered in %.0f ms (wall clock)\n",
                    environment_->name().c_str(), environment_->radiance().desc().width,
                    environment_->radiance().desc().height, environmentMilliseconds_);
    else
        std::printf("environment: procedural sky\n");
    // Frames after the first declare the same graph: the executor reuses its compiled plan.
    std::printf("plan reused: %s (%llu of %u frame(s) reused the previous frame's plan)\n",
                executor_->planReused() ? "yes" : "no",
                static_cast<unsigned long long>(executor_->reusedPlanCount()), options_.frames);
    if (options_.ssr)
        std::printf("ssr: %s%s, view %s, maxIterations %d, maxThickness %g\n",
                    passes::tracerName(options_.ssr->tracer), options_.ssr->glossy.enabled ? " glossy" : "",
                    passes::viewName(options_.ssr->view), options_.ssr->maxIterations,
                    options_.ssr->maxThickness);
    else
        std::printf("ssr: off\n");
    if (statistics_) {
        passes::SsrStatistics s;
        std::memcpy(&s, statistics_->mapped(), sizeof(s));
        std::printf(
            "ssr statistics: %u traced pixels, %u hits, %llu depth samples; steps heat map: black = 0, "
            "white = %u samples per pixel (the frame's maximum)\n",
            s.tracedPixels, s.hitPixels, static_cast<unsigned long long>(s.totalSamples()), s.maxSamples);
    }
    std::printf("passes (GPU time of the last frame%s):\n",

                context_->isCpuDevice() ? "; CPU device: timestamps are CPU time" : "");
    double total = 0.0;
    for (const graph::PassTiming& t : executor_->timings()) {
        std::printf("  %-16s %9.3f ms\n", t.name.c_str(), t.milliseconds);
        total += t.milliseconds;
    }
    std::printf("  %-16s %9.3f ms\n", "total", total);
    std::size_t culled = 0;
    for (bool c : plan.culled)
        culled += c;
    std::printf("culled passes: %zu\n", culled);
    std::printf("transient memory: %.2f MiB with aliasing, %.2f MiB without (%zu block(s))\n",
                double(plan.memory.bytesWithAliasing) / (1024.0 * 1024.0),
                double(plan.memory.bytesWithoutAliasing) / (1024.0 * 1024.0), plan.memory.blocks.size());
    std::printf("wrote %s\n", options_.out.c_str());
}

passes::SsrCamera ssrCameraOf(const scene::FrameUniforms& uniforms, const scene::FrameUniforms& previous,
                              uint32_t index) {
    passes::SsrCamera camera = passes::ssrCamera(uniforms);
    camera.previousView = previous.view;
    camera.previousProjection = previous.projection;
    camera.hasPrevious = index > 0;
    camera.frameIndex = index;
    return camera;
}

int SampleApp::exitCode(const std::string& program) const {
    return cli::exitCodeAfterRun(program, context_->validationLog());
}

int guardedMain(const std::string& program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
        return cli::kExitFailure;
    }
}

} // namespace glint::samples
