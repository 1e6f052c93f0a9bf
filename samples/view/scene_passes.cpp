#include "scene_passes.h"

namespace glint::view {

using passes::PipelineKind;

ScenePasses::ScenePasses(gpu::Context& context)
    : gbuffer_(context), lighting_(context), forward_(context), normalMask_(context), hiz_(context),
      ssr_(context), composite_(context) {}

graph::TextureHandle ScenePasses::addTo(graph::RenderGraph& graph, const passes::SceneInputs& inputs,
                                        PipelineKind pipeline, const std::optional<passes::SsrSettings>& ssr,
                                        const passes::SsrCamera& camera, graph::TextureHandle output,
                                        const passes::EnvironmentMap* environment) {
    graph::TextureHandle color, specular, depth, normalMask;
    if (pipeline == PipelineKind::Deferred) {
        const auto g = gbuffer_.addTo(graph, inputs);
        const auto lit = lighting_.addTo(
            graph, {g.albedo, g.material, g.normalMask, g.depth, inputs.frameUniforms, environment});
        color = lit.color;
        specular = lit.specular;
        depth = g.depth;
        normalMask = g.normalMask;
    } else {
        const auto f = forward_.addTo(graph, inputs, environment);
        color = f.color;
        specular = f.specular;
        depth = f.depth;
        if (ssr) // forward pays for SSR with the normal/mask pre-pass
            normalMask = normalMask_.addTo(graph, inputs, f.depth);
    }
    if (ssr) {
        const auto pyramid =
            ssr->tracer == passes::SsrTracer::HiZ ? hiz_.addTo(graph, depth) : graph::TextureHandle{};
        color =
            ssr_.addTo(graph, {color, depth, normalMask, camera, {}, pyramid, specular, environment}, *ssr)
                .color;
    }
    return composite_.addTo(graph, color, output);
}

} // namespace glint::view
