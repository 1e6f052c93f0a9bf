#pragma once
// What both samples share around their graph: device, scene loading and upload, the
// frame uniforms and output image imported into each frame's graph, running frames,
// writing the PNG and graph exports, and the report (device, per-pass GPU time, memory).
#include "common/scene_frame.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "graph/executor.h"
#include "graph/render_graph.h"
#include "sample_options.h"
#include "scene/frame_uniforms.h"
#include "scene/scene_gpu.h"
#include "ssr/ssr_camera.h"

#include <functional>
#include <memory>

namespace glint::samples {

// SSR's camera for a frame, with the previous frame's matrices and the frame index for
// glossy SSR's temporal accumulation (index 0: no previous frame).
passes::SsrCamera ssrCameraOf(const scene::FrameUniforms& uniforms, const scene::FrameUniforms& previous,
                              uint32_t index);

class SampleApp {
public:
    explicit SampleApp(const SampleOptions& options);

    gpu::Context& context() { return *context_; }
    const scene::SceneGpu& scene() const { return *scene_; }
    // The --environment map, or nullptr (the procedural sky).
    const passes::EnvironmentMap* environment() const { return environment_.get(); }

    // Renders options.frames frames of `pipeline` (passes::SceneFrame), then writes the PNG
    // and exports and prints the report.
    void run(passes::PipelineKind pipeline);

    // After run(): 0, or cli::kExitValidation (3, with a summary on stderr) when the
    // validation layer reported an error.
    int exitCode(const std::string& program) const;

private:
    SampleOptions options_;
    std::unique_ptr<gpu::Context> context_;
    std::unique_ptr<scene::SceneGpu> scene_;
    std::unique_ptr<passes::EnvironmentMap> environment_;
    double environmentMilliseconds_ = 0.0;
    std::unique_ptr<gpu::Buffer> uniforms_;
    std::unique_ptr<gpu::Image> output_;
    std::unique_ptr<gpu::Image> comparison_;
    std::unique_ptr<gpu::Buffer> statistics_;

    std::unique_ptr<graph::GraphExecutor> executor_;
};

// Runs `body` and returns its exit code, turning glint errors into a message on stderr
// and exit code 1 (cli::kExitFailure).
int guardedMain(const std::string& program, const std::function<int()>& body);

} // namespace glint::samples
