#include "common/scene_frame.h"

namespace glint::passes {

SceneFrame::SceneFrame(gpu::Context& context)
    : gbuffer_(context), lighting_(context), forward_(context), normalMask_(context), hiz_(context),
      ssr_(context), composite_(context) {}

SceneFrameTargets SceneFrame::addTo(graph::RenderGraph& graph, const SceneInputs& inputs,
                                    const SceneFrameRequest& request, graph::TextureHandle output) {
    SceneFrameTargets t;
    if (request.pipeline == PipelineKind::Deferred) {
        const auto g = gbuffer_.addTo(graph, inputs);
        const auto lit = lighting_.addTo(
            graph, {g.albedo, g.material, g.normalMask, g.depth, inputs.frameUniforms, request.environment});
        t.sceneColor = lit.color;
        t.specular = lit.specular;
        t.depth = g.depth;
        t.normalMask = g.normalMask;
    } else {
        const auto f = forward_.addTo(graph, inputs, request.environment);
        t.sceneColor = f.color;
        t.specular = f.specular;
        t.depth = f.depth;
        if (request.ssr || request.needNormals)
            t.normalMask = normalMask_.addTo(graph, inputs, f.depth);
    }
    t.shown = t.sceneColor;
    if (request.ssr) {
        if (request.ssr->tracer == SsrTracer::HiZ)
            t.hiz = hiz_.addTo(graph, t.depth, request.camera.depth, request.hizBuild);
        t.chain = ssr_.addTo(graph,
                             {t.sceneColor, t.depth, t.normalMask, request.camera,
                              request.ssrStatisticsReadback, t.hiz, t.specular, request.environment},
                             *request.ssr);
        t.ssr = t.chain.ssr;
        t.shown = t.ssr.color;
    }
    composite_.addTo(graph, t.shown, output);
    return t;
}

SsrCamera ssrCamera(const scene::FrameUniforms& uniforms) {
    SsrCamera camera;
    camera.view = uniforms.view;
    camera.projection = uniforms.projection;
    camera.width = static_cast<uint32_t>(uniforms.viewport.x);
    camera.height = static_cast<uint32_t>(uniforms.viewport.y);
    camera.lightDirection = uniforms.lightDirection;
    camera.lightColor = uniforms.lightColor;
    return camera;
}

} // namespace glint::passes
