#include "ssr/ssr_tiles.h"

#include "gpu/context.h"
#include "graph/pass_context.h"

namespace glint::passes {

using namespace graph;

namespace {

// Mirrors the push constants of shaders/include/ssr_classify_main.glsl.
struct ClassifyParams {
    int32_t width, height;             // the traced images
    int32_t screenWidth, screenHeight; // the normal mask
    float maxRoughness;
};

constexpr VkDeviceSize kArgumentBytes = sizeof(VkDispatchIndirectCommand);

uint32_t tilesAcross(uint32_t pixels, uint32_t tile) {
    return (pixels + tile - 1) / tile;
}

} // namespace

const gpu::ComputePipeline& SsrTileClassifier::pipeline(uint32_t tileWidth, uint32_t tileHeight,
                                                        bool instrumented, bool half) {
    auto& slot = pipelines_[uint64_t(tileWidth) | uint64_t(tileHeight) << 16 |
                            (instrumented ? 1ull << 32 : 0) | (half ? 1ull << 33 : 0)];
    if (!slot) {
        std::vector<gpu::DescriptorBinding> bindings{{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                     {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                                     {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                                     {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
        if (instrumented)
            bindings.push_back({4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, instrumented ? "ssr_classify_tiles_instrumented.comp" : "ssr_classify_tiles.comp",
            bindings, sizeof(ClassifyParams),
            std::vector<gpu::SpecializationConstant>{{0, tileWidth}, {1, tileHeight}, {2, half ? 1u : 0u}});
    }
    return *slot;
}

SsrTileList SsrTileClassifier::addTo(RenderGraph& graph, SsrTileClassification& in) {
    const bool instrumented = in.hits.valid();
    const gpu::ComputePipeline& classify =
        pipeline(in.tileWidth, in.tileHeight, instrumented, in.halfResolution);
    const Extent size = in.size, screen = graph.desc().outputExtent; // the SSR images are output-sized
    const uint32_t across = tilesAcross(size.width, in.tileWidth),
                   down = tilesAcross(size.height, in.tileHeight);
    SsrTileList list;
    list.arguments = graph.createBuffer("ssr-tile-arguments", {kArgumentBytes});
    list.tiles = graph.createBuffer("ssr-tiles", {VkDeviceSize(across) * down * sizeof(uint32_t)});
    graph.addPass(
        "ssr-tile-arguments-reset", PassKind::Transfer,
        [&](PassBuilder& b) { list.arguments = b.write(list.arguments, Access::TransferDst); },
        [arguments = list.arguments](PassContext& ctx) {
            const VkDispatchIndirectCommand empty{0, 1, 1}; // the classification counts x up
            vkCmdUpdateBuffer(ctx.cmd(), ctx.buffer(arguments), 0, sizeof(empty), &empty);
        });
    const ClassifyParams params{int32_t(size.width), int32_t(size.height), int32_t(screen.width),
                                int32_t(screen.height), in.maxRoughness};
    graph.addPass(
        "ssr-classify-tiles", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.normalMask);
            list.arguments = b.write(list.arguments, Access::StorageReadWrite);
            list.tiles = b.write(list.tiles, Access::StorageWrite);
            in.reflection = b.writeStorage(in.reflection);
            if (instrumented)
                in.hits = b.writeStorage(in.hits);
        },
        [&classify, in, list, params, across, down, instrumented](PassContext& ctx) {
            gpu::DescriptorWriter w;
            w.sampledImage(0, ctx.view(in.normalMask), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                           VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                .storageBuffer(1, ctx.buffer(list.arguments), 0, kArgumentBytes)
                .storageBuffer(2, ctx.buffer(list.tiles), 0, VK_WHOLE_SIZE)
                .storageImage(3, ctx.view(in.reflection));
            if (instrumented)
                w.storageImage(4, ctx.view(in.hits));
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, classify.handle());
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, classify.layout());
            vkCmdPushConstants(ctx.cmd(), classify.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params),
                               &params);
            vkCmdDispatch(ctx.cmd(), across, down, 1);
        });
    return list;
}

} // namespace glint::passes
