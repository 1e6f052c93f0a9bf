#include "hiz/hiz_pass.h"

#include "common/depth_input.h"
#include "gpu/context.h"
#include "graph/compiler.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

HiZPass::HiZPass(gpu::Context& context)
    : copy_(context, "hiz_copy.comp",
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}}, 0),
      copyReversed_(context, "hiz_copy.comp",
                    {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                    0, {{0, 1u}}),
      reduce_(context, "hiz_reduce.comp",
              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}}, 0) {}

TextureHandle HiZPass::addTo(RenderGraph& graph, TextureHandle depth, DepthConvention convention) const {
    checkDepthInput(graph, depth, "Hi-Z pass");
    const gpu::ComputePipeline& copy = convention == DepthConvention::Reversed ? copyReversed_ : copy_;
    TextureHandle hiz = graph.createTexture("hiz", {kHiZFormat, TextureSize::relative(), kAllMips});
    const uint32_t levels = textureMips(graph.desc(), graph.desc().resources[hiz.id]);
    auto dispatch = [](VkCommandBuffer cmd, Extent e) {
        vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
    };
    graph.addPass(
        "hiz-mip0", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth);
            hiz = b.writeStorage(hiz, SubresourceRange::mip(0));
        },
        [&copy, depth, hiz, dispatch](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, copy.handle());
            gpu::DescriptorWriter()
                .sampledImage(0, ctx.view(depth), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                              VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                .storageImage(1, ctx.mipView(hiz, 0))
                .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, copy.layout());
            dispatch(ctx.cmd(), ctx.extent(hiz, 0));
        });
    for (uint32_t mip = 1; mip < levels; ++mip) {
        graph.addPass(
            "hiz-mip" + std::to_string(mip), PassKind::Compute,
            [&](PassBuilder& b) {
                b.readStorage(hiz, SubresourceRange::mip(mip - 1));
                hiz = b.writeStorage(hiz, SubresourceRange::mip(mip));
            },
            [this, hiz, mip, dispatch](PassContext& ctx) {
                vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, reduce_.handle());
                gpu::DescriptorWriter()
                    .storageImage(0, ctx.mipView(hiz, mip - 1))
                    .storageImage(1, ctx.mipView(hiz, mip))
                    .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, reduce_.layout());
                dispatch(ctx.cmd(), ctx.extent(hiz, mip));
            });
    }
    return hiz;
}

} // namespace glint::passes
