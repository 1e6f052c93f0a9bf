#include "lighting/lighting_pass.h"

#include "common/environment_map.h"
#include "common/formats.h"
#include "common/frame_entries.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

namespace {
constexpr const char* kName = "lighting";

gpu::GraphicsPipelineDesc lightingPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "lighting.frag";
    d.colorFormats = {kSceneColorFormat, kSpecularFormat};
    d.constants = {environmentConstant(environment)};
    return d;
}
} // namespace

LightingPass::LightingPass(gpu::Context& context)
    : context_(context), pipeline_(context, lightingPipeline(nullptr)) {}

const gpu::GraphicsPipeline& LightingPass::pipelineFor(const EnvironmentMap* environment) const {
    if (!environment)
        return pipeline_;
    if (!mapPipeline_)
        mapPipeline_ = std::make_unique<gpu::GraphicsPipeline>(context_, lightingPipeline(environment));
    return *mapPipeline_;
}

LightingPass::Outputs LightingPass::addTo(RenderGraph& graph, const Inputs& in) const {
    Outputs out;
    out.color = graph.createTexture("scene-color", {kSceneColorFormat});
    out.specular = graph.createTexture("specular", {kSpecularFormat});
    graph.addPass(
        kName, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(in.frameUniforms, Access::UniformRead);
            b.sample(in.albedo);
            b.sample(in.material);
            b.sample(in.normalMask);
            b.sample(in.depth);
            out.color = b.colorAttachment(out.color); // every pixel is written: no clear needed
            out.specular = b.colorAttachment(out.specular);
        },
        [&pipeline = pipelineFor(in.environment), in](PassContext& ctx) {
            PassBindings bindings = ctx.bindPipeline(pipeline);
            bindEnvironment(bindings, in.environment, ctx.view(in.albedo),
                            ctx.gpu().sampler(gpu::SamplerKind::NearestClamp));
            bindings.bind("FrameUniforms", in.frameUniforms)
                .bind("albedoTexture", in.albedo)
                .bind("materialTexture", in.material)
                .bind("normalMaskTexture", in.normalMask)
                .bind("depthTexture", in.depth)
                .commit();
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
        });
    return out;
}

LightingPass::Outputs LightingPass::addTo(RenderGraph& graph, Blackboard& bb) const {
    const Outputs out = addTo(graph, {.albedo = bb.get(kAlbedo, kName),
                                      .material = bb.get(kMaterial, kName),
                                      .normalMask = bb.get(kNormalMask, kName),
                                      .depth = bb.get(kDepth, kName),
                                      .frameUniforms = bb.get(kFrameUniforms, kName),
                                      .environment = environmentOf(bb)});
    bb.put(kSceneColor, out.color, kName);
    bb.put(kColor, out.color, kName);
    bb.put(kSpecular, out.specular, kName);
    return out;
}

} // namespace glint::passes
