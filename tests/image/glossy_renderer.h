#pragma once
// Renders frames of the deferred pipeline with glossy SSR through one executor, so the
// graph's history textures carry over between frames as in a renderer, and reads back
// the glossy chain's targets: what the temporal and ghosting tests look at.
#include "common/scene_frame.h"
#include "gpu/context.h"
#include "gpu/readback.h"
#include "graph/executor.h"
#include "scene/frame_uniforms.h"
#include "scene/scene.h"
#include "scene/scene_gpu.h"

#include <memory>

namespace glint::testing {

struct GlossyFrame {
    scene::FrameUniforms uniforms{};
    bool historyReset = false;
    gpu::HostImage raw;         // RGBA16F: this frame's stochastic reflection, confidence
    gpu::HostImage reflection;  // RGBA16F: what the composite used (denoised), un-premultiplied
    gpu::HostImage historyInfo; // RGBA32F: frames accumulated, moments, view distance
    gpu::HostImage depth;       // D32
    gpu::HostImage normalMask;
    gpu::HostImage color; // SSR's HDR output (settings.view)
};

enum class GlossyCapture { Everything, RawOnly };

class GlossyRenderer {
public:
    GlossyRenderer(gpu::Context& context, const scene::Scene& scene, uint32_t width, uint32_t height);
    ~GlossyRenderer();
    // One frame with `camera`; the previous frame's camera is the last one rendered (none
    // before the first). Reads back every target of GlossyFrame, or only `raw`.
    GlossyFrame render(const scene::Camera& camera, uint32_t frameIndex, const passes::SsrSettings& settings,
                       GlossyCapture capture = GlossyCapture::Everything);

private:
    gpu::Context& ctx_;
    scene::Scene scene_;
    uint32_t width_, height_;
    std::unique_ptr<scene::SceneGpu> sceneGpu_;
    std::unique_ptr<passes::SceneFrame> sceneFrame_;
    std::unique_ptr<graph::GraphExecutor> executor_;
    std::unique_ptr<gpu::Buffer> uniforms_;
    std::unique_ptr<gpu::Image> output_;
    bool hasPrevious_ = false;
    scene::FrameUniforms previous_{};
};

} // namespace glint::testing
