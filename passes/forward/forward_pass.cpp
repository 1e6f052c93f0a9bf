#include "forward/forward_pass.h"

#include "common/environment_map.h"
#include "common/formats.h"
#include "common/frame_entries.h"

namespace glint::passes {

using namespace graph;

namespace {
constexpr const char* kName = "forward";

// A full-screen triangle under everything: no depth test or write, the scene draws over it.
gpu::GraphicsPipelineDesc skyPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "sky.frag";
    d.colorFormats = {kSceneColorFormat, kSpecularFormat};
    d.depthFormat = kDepthFormat;
    d.constants = {environmentConstant(environment)};
    return d;
}

gpu::GraphicsPipelineDesc forwardPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d = scenePipelineDesc("forward.frag", {kSceneColorFormat, kSpecularFormat});
    d.constants.push_back(environmentConstant(environment));
    return d;
}
} // namespace

ForwardPass::ForwardPass(gpu::Context& context)
    : context_(context), procedural_{{context, skyPipeline(nullptr)}, {context, forwardPipeline(nullptr)}} {}

const ForwardPass::Pipelines& ForwardPass::pipelinesFor(const EnvironmentMap* environment) const {
    if (!environment)
        return procedural_;
    if (!map_)
        map_.reset(
            new Pipelines{{context_, skyPipeline(environment)}, {context_, forwardPipeline(environment)}});
    return *map_;
}

ForwardPass::Outputs ForwardPass::addTo(RenderGraph& graph, const Inputs& in) const {
    const scene::SceneGpu& scene = requireScene(in.scene, "Forward");
    Outputs out;
    out.color = graph.createTexture("scene-color", {kSceneColorFormat});
    out.specular = graph.createTexture("specular", {kSpecularFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    graph.addPass(
        kName, PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(in.frameUniforms, Access::UniformRead);
            out.color = b.colorAttachment(out.color); // the sky covers every pixel
            out.specular = b.colorAttachment(out.specular);
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [&pipelines = pipelinesFor(in.environment), &scene, uniforms = in.frameUniforms,
         environment = in.environment](PassContext& ctx) {
            // Without a map the shaders never read the environment bindings; the scene's white
            // texture fills them.
            const VkSampler linear = ctx.gpu().sampler(gpu::SamplerKind::LinearClamp);
            auto bindMap = [&](PassBindings& b) {
                bindEnvironment(b, environment, scene.whiteView(), linear);
            };
            PassBindings sky = ctx.bindPipeline(pipelines.sky);
            bindMap(sky);
            sky.bind("FrameUniforms", uniforms).commit();
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
            drawScene(ctx, scene, pipelines.scene, uniforms, bindMap);
        });
    return out;
}

ForwardPass::Outputs ForwardPass::addTo(RenderGraph& graph, Blackboard& bb) const {
    const Outputs out = addTo(graph, {.scene = bb.get(kScene, kName),
                                      .frameUniforms = bb.get(kFrameUniforms, kName),
                                      .environment = environmentOf(bb)});
    bb.put(kSceneColor, out.color, kName);
    bb.put(kColor, out.color, kName);
    bb.put(kSpecular, out.specular, kName);
    bb.put(kDepth, out.depth, kName);
    return out;
}

} // namespace glint::passes
