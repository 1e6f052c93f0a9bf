#include "gbuffer/gbuffer_pass.h"

#include "common/formats.h"
#include "common/frame_entries.h"

namespace glint::passes {

using namespace graph;

namespace {
constexpr const char* kName = "gbuffer";
}

GBufferPass::GBufferPass(gpu::Context& context)
    : pipeline_(context,
                scenePipelineDesc("gbuffer.frag", {kAlbedoFormat, kMaterialFormat, kNormalMaskFormat})) {}

GBufferPass::Outputs GBufferPass::addTo(RenderGraph& graph, const Inputs& in) const {
    const scene::SceneGpu& scene = requireScene(in.scene, "G-buffer");
    Outputs out;
    out.albedo = graph.createTexture("gbuffer-albedo", {kAlbedoFormat});
    out.material = graph.createTexture("gbuffer-material", {kMaterialFormat});
    out.normalMask = graph.createTexture("normal-mask", {kNormalMaskFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    graph.addPass(
        kName, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(in.frameUniforms, Access::UniformRead);
            out.albedo = b.colorAttachment(out.albedo, ClearValue::rgba(0, 0, 0, 0));
            out.material = b.colorAttachment(out.material, ClearValue::rgba(0, 0, 0, 0));
            out.normalMask =
                b.colorAttachment(out.normalMask, ClearValue::rgba(0, 0, 0, 0)); // mask 0: no SSR
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [this, &scene, uniforms = in.frameUniforms](PassContext& ctx) {
            drawScene(ctx, scene, pipeline_, uniforms);
        });
    return out;
}

GBufferPass::Outputs GBufferPass::addTo(RenderGraph& graph, Blackboard& bb) const {
    const Outputs out =
        addTo(graph, {.scene = bb.get(kScene, kName), .frameUniforms = bb.get(kFrameUniforms, kName)});
    bb.put(kAlbedo, out.albedo, kName);
    bb.put(kMaterial, out.material, kName);
    bb.put(kNormalMask, out.normalMask, kName);
    bb.put(kDepth, out.depth, kName);
    return out;
}

} // namespace glint::passes
