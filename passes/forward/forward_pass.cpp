#include "forward/forward_pass.h"

#include "common/environment_map.h"
#include "common/formats.h"
#include "gpu/context.h"
#include "scene/frame_uniforms.h"

namespace glint::passes {

using namespace graph;

namespace {
// sky.frag's and forward.frag's GLINT_ENVIRONMENT_BINDING.
constexpr uint32_t kSkyEnvironmentBinding = 1;
constexpr uint32_t kSceneEnvironmentBinding = 2;

void addEnvironment(gpu::GraphicsPipelineDesc& d, uint32_t first, const EnvironmentMap* environment) {
    for (const gpu::DescriptorBinding& b : environmentBindings(first))
        d.bindings.push_back(b);
    d.constants.push_back(environmentConstant(environment));
}

// A full-screen triangle under everything: no depth test or write, the scene draws over it.
gpu::GraphicsPipelineDesc skyPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "sky.frag";
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}};
    addEnvironment(d, kSkyEnvironmentBinding, environment);
    d.colorFormats = {kSceneColorFormat, kSpecularFormat};
    d.depthFormat = kDepthFormat;
    return d;
}

gpu::GraphicsPipelineDesc forwardPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d = scenePipelineDesc("forward.frag", {kSceneColorFormat, kSpecularFormat});
    addEnvironment(d, kSceneEnvironmentBinding, environment);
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

ForwardPass::Outputs ForwardPass::addTo(RenderGraph& graph, const SceneInputs& inputs,
                                        const EnvironmentMap* environment) const {
    Outputs out;
    out.color = graph.createTexture("scene-color", {kSceneColorFormat});
    out.specular = graph.createTexture("specular", {kSpecularFormat});
    out.depth = graph.createTexture("depth", {kDepthFormat});
    graph.addPass(
        "forward", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(inputs.frameUniforms, Access::UniformRead);
            out.color = b.colorAttachment(out.color); // the sky covers every pixel
            out.specular = b.colorAttachment(out.specular);
            out.depth = b.depthAttachment(out.depth, ClearValue::depthValue(1.0f));
        },
        [&pipelines = pipelinesFor(environment), &scene = inputs.scene, uniforms = inputs.frameUniforms,
         environment](PassContext& ctx) {
            // Without a map the shaders never read the environment bindings; the scene's white
            // texture fills them.
            const VkSampler linear = ctx.gpu().sampler(gpu::SamplerKind::LinearClamp);
            auto bindMap = [&](gpu::DescriptorWriter& w, uint32_t first) {
                bindEnvironment(w, first, environment, scene.whiteView(), linear);
            };
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.sky.handle());
            gpu::DescriptorWriter sky;
            sky.uniformBuffer(0, ctx.buffer(uniforms), 0, sizeof(scene::FrameUniforms));
            bindMap(sky, kSkyEnvironmentBinding);
            sky.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.sky.layout());
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
            drawScene(ctx, scene, pipelines.scene, ctx.buffer(uniforms),
                      [&](gpu::DescriptorWriter& w) { bindMap(w, kSceneEnvironmentBinding); });
        });
    return out;
}

} // namespace glint::passes
