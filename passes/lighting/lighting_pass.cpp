#include "lighting/lighting_pass.h"

#include "common/environment_map.h"
#include "common/formats.h"
#include "gpu/context.h"
#include "graph/pass_context.h"
#include "scene/frame_uniforms.h"

namespace glint::passes {

using namespace graph;

namespace {
constexpr uint32_t kEnvironmentBinding = 5; // lighting.frag's GLINT_ENVIRONMENT_BINDING

gpu::GraphicsPipelineDesc lightingPipeline(const EnvironmentMap* environment) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "fullscreen.vert";
    d.fragmentShader = "lighting.frag";
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                  {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                  {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                  {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}};
    for (const gpu::DescriptorBinding& b : environmentBindings(kEnvironmentBinding))
        d.bindings.push_back(b);
    d.constants = {environmentConstant(environment)};
    d.colorFormats = {kSceneColorFormat, kSpecularFormat};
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
        "lighting", PassKind::Graphics,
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
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
            gpu::DescriptorWriter w;
            w.uniformBuffer(0, ctx.buffer(in.frameUniforms), 0, sizeof(scene::FrameUniforms))
                .sampledImage(1, ctx.view(in.albedo), nearest, ro)
                .sampledImage(2, ctx.view(in.material), nearest, ro)
                .sampledImage(3, ctx.view(in.normalMask), nearest, ro)
                .sampledImage(4, ctx.view(in.depth), nearest, ro);
            bindEnvironment(w, kEnvironmentBinding, in.environment, ctx.view(in.albedo), nearest);
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout());
            vkCmdDraw(ctx.cmd(), 3, 1, 0, 0);
        });
    return out;
}

} // namespace glint::passes
