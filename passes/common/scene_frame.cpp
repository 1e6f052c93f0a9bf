#include "common/scene_frame.h"

#include "common/frame_entries.h"

namespace glint::passes {

using namespace graph;

SceneFrame::SceneFrame(gpu::Context& context)
    : gbuffer_(context), lighting_(context), forward_(context), normalMask_(context), hiz_(context),
      ssr_(context), vignette_(context), composite_(context) {}

SceneFrame::Outputs SceneFrame::addTo(RenderGraph& graph, const Inputs& in,
                                      const SceneFrameRequest& request) const {
    Blackboard bb;
    bb.put(kScene, in.scene, "frame");
    bb.put(kFrameUniforms, in.frameUniforms, "frame");
    bb.put(kOutput, in.output, "frame");
    return addTo(graph, bb, request, in.comparison);
}

SceneFrame::Outputs SceneFrame::addTo(RenderGraph& graph, Blackboard& bb, const SceneFrameRequest& request,
                                      TextureHandle comparison) const {
    bb.put(kEnvironment, request.environment, "frame");
    if (request.pipeline == PipelineKind::Deferred) {
        gbuffer_.addTo(graph, bb);
        lighting_.addTo(graph, bb);
    } else {
        forward_.addTo(graph, bb);
        if (request.ssr || request.needNormals) // forward pays for SSR with the normal/mask pre-pass
            normalMask_.addTo(graph, bb);
    }
    Outputs out;
    if (request.ssr) {
        bb.put(kSsrCamera, request.camera, "frame");
        if (request.ssrStatisticsReadback.valid())
            bb.put(kSsrStatisticsReadback, request.ssrStatisticsReadback, "frame");
        if (request.ssr->tracer == SsrTracer::HiZ)
            hiz_.addTo(graph, bb, {.convention = request.camera.depth, .build = request.hizBuild});
        out.chain = ssr_.addTo(graph, bb, *request.ssr);
        out.ssr = out.chain.ssr;
    }
    if (request.vignette)
        vignette_.addTo(graph, bb, *request.vignette);
    out.shown = bb.get(kColor, "composite");
    out.output = composite_.addTo(graph, bb).target;
    if (comparison.valid())
        composite_.addTo(graph, {.color = bb.get(kSceneColor, "composite-no-ssr"), .target = comparison}, {},
                         "composite-no-ssr");
    out.sceneColor = bb.get(kSceneColor, "frame");
    out.specular = bb.get(kSpecular, "frame");
    out.depth = bb.get(kDepth, "frame");
    const TextureHandle* normalMask = bb.find(kNormalMask);
    const TextureHandle* hiz = bb.find(kHiZ);
    out.normalMask = normalMask ? *normalMask : TextureHandle{};
    out.hiz = hiz ? *hiz : TextureHandle{};
    return out;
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
