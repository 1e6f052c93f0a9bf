#include "ssr/ssr_upsample.h"

#include "gpu/context.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

const gpu::ComputePipeline& SsrUpsampler::pipeline(bool instrumented) {
    auto& slot = pipelines_[instrumented ? 1 : 0];
    if (!slot) {
        std::vector<gpu::DescriptorBinding> bindings{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                                                     {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                     {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                     {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                     {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
        if (instrumented) {
            bindings.push_back({6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER});
            bindings.push_back({7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
        }
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, instrumented ? "ssr_upsample_instrumented.comp" : "ssr_upsample.comp", bindings,
            sizeof(float));
    }
    return *slot;
}

void SsrUpsampler::addTo(RenderGraph& graph, SsrUpsample& in) {
    const bool instrumented = in.hits.valid();
    const gpu::ComputePipeline& upsample = pipeline(instrumented);
    graph.addPass(
        "ssr-upsample", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.depth);
            b.sample(in.normalMask);
            b.sample(in.halfReflection);
            in.reflection = b.writeStorage(in.reflection);
            if (instrumented) {
                b.sample(in.halfHits);
                in.hits = b.writeStorage(in.hits);
            }
        },
        [&upsample, in, instrumented](PassContext& ctx) {
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            const UploadedRange cameraData = ctx.uploadUniform(in.camera);
            gpu::DescriptorWriter w;
            w.uniformBuffer(0, cameraData.buffer, cameraData.offset, cameraData.size)
                .sampledImage(2, ctx.view(in.depth), nearest, ro)
                .sampledImage(3, ctx.view(in.normalMask), nearest, ro)
                .sampledImage(4, ctx.view(in.halfReflection), nearest, ro)
                .storageImage(5, ctx.view(in.reflection));
            if (instrumented)
                w.sampledImage(6, ctx.view(in.halfHits), nearest, ro).storageImage(7, ctx.view(in.hits));
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, upsample.handle());
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, upsample.layout());
            vkCmdPushConstants(ctx.cmd(), upsample.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(float),
                               &in.maxRoughness);
            const Extent e = ctx.extent(in.reflection);
            vkCmdDispatch(ctx.cmd(), (e.width + 7) / 8, (e.height + 7) / 8, 1);
        });
}

} // namespace glint::passes
