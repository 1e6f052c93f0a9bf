#include "hiz/hiz_pass.h"

#include "common/depth_input.h"
#include "core/error.h"
#include "gpu/context.h"
#include "graph/compiler.h"
#include "graph/pass_context.h"

#include <string>

namespace glint::passes {

using namespace graph;

namespace {

// Must match hiz_single_pass.comp.
constexpr uint32_t kMaxLevels = 16;
constexpr uint32_t kTile = 64;
constexpr VkDeviceSize kCounterBytes = 4;

struct SinglePassParams {
    int32_t width;
    int32_t height;
    int32_t levelCount;
    uint32_t groupCount;
};

} // namespace

const char* hiZBuildName(HiZBuild build) {
    return build == HiZBuild::SingleDispatch ? "single" : "per-level";
}

HiZPass::HiZPass(gpu::Context& context)
    : singlePass_(context, "hiz_single_pass.comp",
                  {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                   {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kMaxLevels},
                   {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                  sizeof(SinglePassParams)),
      singlePassReversed_(context, "hiz_single_pass.comp",
                          {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kMaxLevels},
                           {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                          sizeof(SinglePassParams), {{0, 1u}}),
      copy_(context, "hiz_copy.comp",
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}}, 0),
      copyReversed_(context, "hiz_copy.comp",
                    {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                    0, {{0, 1u}}),
      reduce_(context, "hiz_reduce.comp",
              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}}, 0) {}

TextureHandle HiZPass::addTo(RenderGraph& graph, TextureHandle depth, DepthConvention convention,
                             HiZBuild build) const {
    checkDepthInput(graph, depth, "Hi-Z pass");
    const bool reversed = convention == DepthConvention::Reversed;
    TextureHandle hiz = graph.createTexture("hiz", {kHiZFormat, TextureSize::relative(), kAllMips});
    const uint32_t levels = textureMips(graph.desc(), graph.desc().resources[hiz.id]);
    if (levels > kMaxLevels)
        throw Error("Hi-Z pass: a pyramid of " + std::to_string(levels) + " levels is more than the " +
                    std::to_string(kMaxLevels) + " the shader supports");
    return build == HiZBuild::SingleDispatch ? addSingleDispatch(graph, depth, hiz, levels, reversed)
                                             : addPerLevel(graph, depth, hiz, levels, reversed);
}

TextureHandle HiZPass::addSingleDispatch(RenderGraph& graph, TextureHandle depth, TextureHandle hiz,
                                         uint32_t levels, bool reversed) const {
    const gpu::ComputePipeline& pipeline = reversed ? singlePassReversed_ : singlePass_;
    // The counter that elects the last workgroup starts at zero in every frame.
    BufferHandle counter = graph.createBuffer("hiz-counter", {kCounterBytes});
    graph.addPass(
        "hiz-counter-clear", PassKind::Transfer,
        [&](PassBuilder& b) { counter = b.write(counter, Access::TransferDst); },
        [counter](PassContext& ctx) {
            vkCmdFillBuffer(ctx.cmd(), ctx.buffer(counter), 0, kCounterBytes, 0);
        });
    graph.addPass(
        "hiz-pyramid", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(depth);
            counter = b.write(counter, Access::StorageReadWrite);
            hiz = b.writeStorage(hiz);
        },
        [&pipeline, depth, hiz, counter, levels](PassContext& ctx) {
            const Extent size = ctx.extent(hiz, 0);
            const uint32_t groupsX = (size.width + kTile - 1) / kTile;
            const uint32_t groupsY = (size.height + kTile - 1) / kTile;
            gpu::DescriptorWriter w;
            w.sampledImage(0, ctx.view(depth), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                           VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);
            // Array elements past the last level are never touched; they repeat the last
            // level so that every element of the binding is a valid descriptor.
            VkImageView views[kMaxLevels];
            for (uint32_t i = 0; i < kMaxLevels; ++i)
                views[i] = ctx.mipView(hiz, std::min(i, levels - 1));
            w.storageImageArray(1, views, kMaxLevels);
            w.storageBuffer(2, ctx.buffer(counter), 0, kCounterBytes);
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout());
            const SinglePassParams params{int32_t(size.width), int32_t(size.height), int32_t(levels),
                                          groupsX * groupsY};
            vkCmdPushConstants(ctx.cmd(), pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params),
                               &params);
            vkCmdDispatch(ctx.cmd(), groupsX, groupsY, 1);
        });
    return hiz;
}

TextureHandle HiZPass::addPerLevel(RenderGraph& graph, TextureHandle depth, TextureHandle hiz,
                                   uint32_t levels, bool reversed) const {
    const gpu::ComputePipeline& copy = reversed ? copyReversed_ : copy_;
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
