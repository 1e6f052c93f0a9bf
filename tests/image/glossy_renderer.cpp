#include "glossy_renderer.h"

#include "common/formats.h"
#include "core/error.h"
#include "gpu/buffer.h"
#include "render_capture.h"

namespace glint::testing {

GlossyRenderer::GlossyRenderer(gpu::Context& context, const scene::Scene& scene, uint32_t width,
                               uint32_t height)
    : ctx_(context), scene_(scene), width_(width), height_(height) {
    sceneGpu_ = std::make_unique<scene::SceneGpu>(ctx_, scene_);
    sceneFrame_ = std::make_unique<passes::SceneFrame>(ctx_);
    executor_ = std::make_unique<graph::GraphExecutor>(ctx_);
    uniforms_ = std::make_unique<gpu::Buffer>(ctx_, sizeof(scene::FrameUniforms),
                                              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::Upload);
    output_ = std::make_unique<gpu::Image>(
        ctx_, gpu::ImageDesc{"output", passes::kOutputFormat, width, height, 1, 1,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
}

GlossyRenderer::~GlossyRenderer() = default;

GlossyFrame GlossyRenderer::render(const scene::Camera& camera, uint32_t frameIndex,
                                   const passes::SsrSettings& settings, GlossyCapture capture) {
    scene::Scene moved = scene_;
    moved.camera = camera;
    GlossyFrame frame;
    frame.uniforms = scene::makeFrameUniforms(moved, width_, height_);
    uniforms_->upload(&frame.uniforms, sizeof(frame.uniforms));

    graph::RenderGraph graph({width_, height_});
    const auto frameUniforms =
        graph.importBuffer("frame-uniforms", *uniforms_, graph::ImportedState::hostWritten());
    const auto out = graph.importTexture("output", *output_, graph::ImportedState::leftForTransferRead());
    passes::SceneFrameRequest request;
    request.ssr = settings;
    request.camera = passes::ssrCamera(frame.uniforms);
    request.camera.hasPrevious = hasPrevious_;
    request.camera.previousView = previous_.view;
    request.camera.previousProjection = previous_.projection;
    request.camera.frameIndex = frameIndex;
    const passes::SceneFrame::Outputs t = sceneFrame_->addTo(
        graph, {.scene = sceneGpu_.get(), .frameUniforms = frameUniforms, .output = out}, request);
    frame.historyReset = t.chain.historyReset;
    Capture captures[9];
    if (t.chain.raw.valid()) // glossy on
        captures[0].add(ctx_, graph, t.chain.raw, passes::kSceneColorFormat, "raw-copy");
    if (capture == GlossyCapture::Everything) {
        captures[1].add(ctx_, graph, t.ssr.reflection, passes::kSceneColorFormat, "reflection-copy");
        if (t.chain.historyInfo.valid())
            captures[2].add(ctx_, graph, t.chain.historyInfo, VK_FORMAT_R32G32B32A32_SFLOAT, "info-copy");
        captures[3].add(ctx_, graph, t.depth, passes::kDepthFormat, "depth-copy");
        captures[4].add(ctx_, graph, t.normalMask, passes::kNormalMaskFormat, "normal-copy");
        captures[5].add(ctx_, graph, t.ssr.color, passes::kSceneColorFormat, "color-copy");
        captures[6].add(ctx_, graph, t.sceneColor, passes::kSceneColorFormat, "scene-color-copy");
        captures[7].add(ctx_, graph, t.specular, passes::kSpecularFormat, "specular-copy");
        if (t.ssr.hits.valid())
            captures[8].add(ctx_, graph, t.ssr.hits, VK_FORMAT_R32G32B32A32_SFLOAT, "hits-copy");
    }
    for (const graph::PassDecl& pass : graph.desc().passes)
        frame.passes.push_back(pass.name);
    executor_->execute(graph);
    hasPrevious_ = true;
    previous_ = frame.uniforms;
    frame.raw = captures[0].read(ctx_);
    if (capture == GlossyCapture::Everything) {
        frame.reflection = captures[1].read(ctx_);
        frame.historyInfo = captures[2].read(ctx_);
        frame.depth = captures[3].read(ctx_);
        frame.normalMask = captures[4].read(ctx_);
        frame.color = captures[5].read(ctx_);
        frame.sceneColor = captures[6].read(ctx_);
        frame.specular = captures[7].read(ctx_);
        frame.hits = captures[8].read(ctx_);
    }
    return frame;
}

RenderResult renderGlossyCapture(gpu::Context& context, const scene::Scene& scene, uint32_t width,
                                 uint32_t height, passes::SsrSettings settings, uint32_t frames) {
    if (!settings.glossy.enabled || frames == 0)
        throw Error("renderGlossyCapture: needs glossy SSR and at least one frame");
    settings.instrument = true;
    GlossyRenderer renderer(context, scene, width, height);
    GlossyFrame last;
    for (uint32_t i = 0; i < frames; ++i)
        last = renderer.render(scene.camera, i, settings,
                               i + 1 < frames ? GlossyCapture::RawOnly : GlossyCapture::Everything);
    RenderResult r;
    r.uniforms = last.uniforms;
    r.depth = std::move(last.depth);
    r.normalMask = std::move(last.normalMask);
    r.sceneColor = std::move(last.sceneColor);
    r.ssrColor = std::move(last.color);
    r.hits = std::move(last.hits);
    r.ssrReflection = std::move(last.reflection);
    r.specular = std::move(last.specular);
    return r;
}

} // namespace glint::testing
