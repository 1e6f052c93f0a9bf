#pragma once
// A whole frame of the built-in pipelines, composed from the passes: deferred
// (G-buffer -> lighting) or forward (forward -> normal/mask pre-pass when SSR or the
// caller needs normals), then SSR with the Hi-Z pyramid when its tracer needs one, then
// Composite. Tools and tests that render many configurations share this composition;
// the samples spell theirs out in main() to show how passes are put together.
#include "common/scene_geometry.h"
#include "common/ssr_chain.h"
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
#include "gbuffer/gbuffer_pass.h"
#include "hiz/hiz_pass.h"
#include "lighting/lighting_pass.h"
#include "normal_mask/normal_mask_pass.h"
#include "scene/frame_uniforms.h"

#include <optional>

namespace glint::passes {

enum class PipelineKind { Deferred, Forward };

struct SceneFrameRequest {
    PipelineKind pipeline = PipelineKind::Deferred;
    std::optional<SsrSettings> ssr;            // nullopt: SSR off
    graph::BufferHandle ssrStatisticsReadback; // optional, instrumented SSR only
    bool needNormals = false;                  // make normal+mask even without SSR (forward)
    SsrCamera camera;                          // for SSR: ssrCamera(the frame's uniforms)
    HiZBuild hizBuild = HiZBuild::SingleDispatch;
    const EnvironmentMap* environment = nullptr; // nullptr: the procedural sky
};

// SSR's camera from glint's scene frame uniforms (standard depth, the uniforms' viewport).
SsrCamera ssrCamera(const scene::FrameUniforms& uniforms);

struct SceneFrameTargets {
    graph::TextureHandle sceneColor; // lit HDR color before SSR
    graph::TextureHandle specular;   // environment specular weight + roughness
    graph::TextureHandle depth;
    graph::TextureHandle normalMask; // invalid for forward without SSR or needNormals
    graph::TextureHandle hiz;        // valid with the hiz tracer
    SsrOutputs ssr;                  // valid with SSR
    SsrChainOutputs chain;           // with glossy SSR: the chain's intermediate targets
    graph::TextureHandle shown;      // what Composite wrote to the output
};

class SceneFrame {
public:
    explicit SceneFrame(gpu::Context& context);
    // Writes `output` (R8G8B8A8_SRGB) and returns the intermediate targets.
    SceneFrameTargets addTo(graph::RenderGraph& graph, const SceneInputs& inputs,
                            const SceneFrameRequest& request, graph::TextureHandle output);

private:
    GBufferPass gbuffer_;
    LightingPass lighting_;
    ForwardPass forward_;
    NormalMaskPass normalMask_;
    HiZPass hiz_;
    SsrChain ssr_;
    CompositePass composite_;
};

} // namespace glint::passes
