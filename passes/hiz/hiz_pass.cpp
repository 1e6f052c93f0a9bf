#include "hiz/hiz_pass.h"

#include "common/depth_input.h"
#include "common/frame_entries.h"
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
    : singlePass_(context, "hiz_single_pass.comp"),
      singlePassReversed_(context, "hiz_single_pass.comp", {{0, 1u}}), copy_(context, "hiz_copy.comp"),
      copyReversed_(context, "hiz_copy.comp", {{0, 1u}}), reduce_(context, "hiz_reduce.comp") {}

HiZPass::Outputs HiZPass::addTo(RenderGraph& graph, const Inputs& in, const HiZSettings& settings) const {
    checkDepthInput(graph, in.depth, "Hi-Z pass");
    const bool reversed = settings.convention == DepthConvention::Reversed;
    TextureHandle hiz = graph.createTexture("hiz", {kHiZFormat, TextureSize::relative(), kAllMips});
    const uint32_t levels = textureMips(graph.desc(), graph.desc().resources[hiz.id]);
    if (levels > kMaxLevels)
        throw Error("Hi-Z pass: a pyramid of " + std::to_string(levels) + " levels is more than the " +
                    std::to_string(kMaxLevels) + " the shader supports");
    return {.pyramid = settings.build == HiZBuild::SingleDispatch
                           ? addSingleDispatch(graph, in.depth, hiz, levels, reversed)
                           : addPerLevel(graph, in.depth, hiz, levels, reversed)};
}

HiZPass::Outputs HiZPass::addTo(RenderGraph& graph, Blackboard& bb, const HiZSettings& settings) const {
    const Outputs out = addTo(graph, {.depth = bb.get(kDepth, "hiz")}, settings);
    bb.put(kHiZ, out.pyramid, "hiz");
    return out;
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
            const SinglePassParams params{int32_t(size.width), int32_t(size.height), int32_t(levels),
                                          groupsX * groupsY};
            ctx.bindPipeline(pipeline)
                .bind("depthTexture", depth)
                .bindMipChain("levels", hiz)
                .bind("Counter", counter)
                .pushConstants(params)
                .commit();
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
            ctx.bindPipeline(copy).bind("depthTexture", depth).bindMip("level0", hiz, 0).commit();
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
                ctx.bindPipeline(reduce_).bindMip("below", hiz, mip - 1).bindMip("level", hiz, mip).commit();
                dispatch(ctx.cmd(), ctx.extent(hiz, mip));
            });
    }
    return hiz;
}

} // namespace glint::passes
