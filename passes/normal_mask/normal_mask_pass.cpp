#include "normal_mask/normal_mask_pass.h"

#include "common/formats.h"
#include "common/frame_entries.h"

namespace glint::passes {

using namespace graph;

namespace {
constexpr const char* kName = "normal-mask";

gpu::GraphicsPipelineDesc normalMaskPipeline() {
    gpu::GraphicsPipelineDesc d = scenePipelineDesc("normal_mask.frag", {kNormalMaskFormat});
    d.depthWrite = false;
    d.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL; // scene.vert is invariant: same depth as forward
    return d;
}
} // namespace

NormalMaskPass::NormalMaskPass(gpu::Context& context) : pipeline_(context, normalMaskPipeline()) {}

NormalMaskPass::Outputs NormalMaskPass::addTo(RenderGraph& graph, const Inputs& in) const {
    const scene::SceneGpu& scene = requireScene(in.scene, "Normal/mask");
    Outputs out{.normalMask = graph.createTexture("normal-mask", {kNormalMaskFormat})};
    graph.addPass(
        kName, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(in.frameUniforms, Access::UniformRead);
            b.depthReadOnly(in.depth);
            out.normalMask =
                b.colorAttachment(out.normalMask, ClearValue::rgba(0, 0, 0, 0)); // mask 0: no SSR
        },
        [this, &scene, uniforms = in.frameUniforms](PassContext& ctx) {
            drawScene(ctx, scene, pipeline_, uniforms);
        });
    return out;
}

NormalMaskPass::Outputs NormalMaskPass::addTo(RenderGraph& graph, Blackboard& bb) const {
    const Outputs out = addTo(graph, {.scene = bb.get(kScene, kName),
                                      .frameUniforms = bb.get(kFrameUniforms, kName),
                                      .depth = bb.get(kDepth, kName)});
    bb.put(kNormalMask, out.normalMask, kName);
    return out;
}

} // namespace glint::passes
