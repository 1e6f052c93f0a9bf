#pragma once
// Renders frames of the deferred pipeline with glossy SSR through one executor, so the
// graph's history textures carry over between frames as in a renderer, and reads back
// the glossy chain's targets: what the temporal and ghosting tests look at.
#include "common/scene_frame.h"
#include "gpu/context.h"
#include "gpu/readback.h"
#include "graph/executor.h"
#include "render_helpers.h"
#include "scene/frame_uniforms.h"
#include "scene/scene.h"
#include "scene/scene_gpu.h"

#include <memory>
#include <string>
#include <vector>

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
    // For the ray-traced reference comparison (reference_comparison.h):
    gpu::HostImage sceneColor, specular; // lit HDR colour before SSR; specular weight + roughness
    gpu::HostImage hits;                 // this frame's trace status (settings.writesHits() only)
    std::vector<std::string> passes;     // the frame graph's pass names, in declaration order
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

// Glossy SSR at the scene's static camera: `frames` frames through one GlossyRenderer (the
// history accumulates, frame indices 0..frames-1), the last one read back as
// renderScene's capture would (RenderResult's depth, normalMask, sceneColor, ssrColor,
// hits, ssrReflection = the denoised reflection the composite used, specular), so
// compareWithReference (reference_comparison.h) takes it. `settings.glossy.enabled` must
// be on; the hits are captured (instrumented variant).
RenderResult renderGlossyCapture(gpu::Context& context, const scene::Scene& scene, uint32_t width,
                                 uint32_t height, passes::SsrSettings settings, uint32_t frames);

} // namespace glint::testing
