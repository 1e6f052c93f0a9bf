#pragma once
// A whole frame of the built-in pipelines, composed from the passes through a blackboard:
// deferred (G-buffer -> lighting) or forward (forward -> normal/mask pre-pass when SSR or
// the caller needs normals), then SSR with the Hi-Z pyramid when its tracer needs one,
// the optional vignette, then Composite. The one composition of glint's pipelines: the
// samples, glint-view, the tools and the tests all render through it.
#include "common/environment_map.h"
#include "common/scene_geometry.h"
#include "common/ssr_chain.h"
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
#include "gbuffer/gbuffer_pass.h"
#include "graph/blackboard.h"
#include "hiz/hiz_pass.h"
#include "lighting/lighting_pass.h"
#include "normal_mask/normal_mask_pass.h"
#include "scene/frame_uniforms.h"
#include "vignette/vignette_pass.h"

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
    std::optional<VignetteSettings> vignette;    // nullopt: no vignette (docs/PASSES.md's example)
    const EnvironmentMap* environment = nullptr; // nullptr: the procedural sky
};

// SSR's camera from glint's scene frame uniforms (standard depth, the uniforms' viewport).
SsrCamera ssrCamera(const scene::FrameUniforms& uniforms);

class SceneFrame {
public:
    struct Inputs {
        const scene::SceneGpu* scene = nullptr;
        graph::BufferHandle frameUniforms;
        graph::TextureHandle output;     // R8G8B8A8_SRGB
        graph::TextureHandle comparison; // optional: the lit scene without SSR, composited too
    };
    struct Outputs {
        graph::TextureHandle sceneColor; // lit HDR color before SSR
        graph::TextureHandle specular;   // environment specular weight + roughness
        graph::TextureHandle depth;
        graph::TextureHandle normalMask; // invalid for forward without SSR or needNormals
        graph::TextureHandle hiz;        // valid with the hiz tracer
        SsrPass::Outputs ssr;            // valid with SSR
        SsrChain::Outputs chain;         // with glossy SSR: the chain's intermediate targets
        graph::TextureHandle shown;      // the HDR colour Composite wrote to the output
        graph::TextureHandle output;     // the output's new version
    };

    explicit SceneFrame(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const SceneFrameRequest& request) const;
    // The same on a blackboard the caller has published kScene, kFrameUniforms and kOutput
    // on; the passes' entries stay there for passes the caller adds after.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard, const SceneFrameRequest& request,
                  graph::TextureHandle comparison = {}) const;

private:
    GBufferPass gbuffer_;
    LightingPass lighting_;
    ForwardPass forward_;
    NormalMaskPass normalMask_;
    HiZPass hiz_;
    SsrChain ssr_;
    VignettePass vignette_;
    CompositePass composite_;
};

} // namespace glint::passes
