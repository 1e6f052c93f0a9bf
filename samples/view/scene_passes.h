#pragma once
// The two pipelines the viewer switches between, composed from glint's passes the way
// glint-deferred and glint-forward do it: deferred (G-buffer -> lighting) or forward
// (forward -> normal/mask pre-pass for SSR), then SSR (with the Hi-Z pyramid for the hiz
// tracer), then Composite into the frame's sRGB output.
#include "common/environment_map.h"
#include "common/scene_frame.h"

#include <optional>

namespace glint::view {

class ScenePasses {
public:
    explicit ScenePasses(gpu::Context& context);
    // Writes `output` (R8G8B8A8_SRGB) and returns its new version.
    graph::TextureHandle addTo(graph::RenderGraph& graph, const passes::SceneInputs& inputs,
                               passes::PipelineKind pipeline, const std::optional<passes::SsrSettings>& ssr,
                               const passes::SsrCamera& camera, graph::TextureHandle output,
                               const passes::EnvironmentMap* environment = nullptr);

private:
    passes::GBufferPass gbuffer_;
    passes::LightingPass lighting_;
    passes::ForwardPass forward_;
    passes::NormalMaskPass normalMask_;
    passes::HiZPass hiz_;
    passes::SsrPass ssr_;
    passes::CompositePass composite_;
};

} // namespace glint::view
