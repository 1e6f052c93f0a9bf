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
                                                        bool instrumented, bool half) const {
    auto& slot = pipelines_[uint64_t(tileWidth) | uint64_t(tileHeight) << 16 |
                            (instrumented ? 1ull << 32 : 0) | (half ? 1ull << 33 : 0)];
    if (!slot)
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, instrumented ? "ssr_classify_tiles_instrumented.comp" : "ssr_classify_tiles.comp",
            std::vector<gpu::SpecializationConstant>{{0, tileWidth}, {1, tileHeight}, {2, half ? 1u : 0u}});
    return *slot;
}

SsrTileClassifier::Outputs SsrTileClassifier::addTo(RenderGraph& graph, const Inputs& in) const {
    const bool instrumented = in.hits.valid();
    const gpu::ComputePipeline& classify =
        pipeline(in.tileWidth, in.tileHeight, instrumented, in.halfResolution);
    const Extent size = in.size, screen = graph.desc().outputExtent; // the SSR images are output-sized
    const uint32_t across = tilesAcross(size.width, in.tileWidth),
                   down = tilesAcross(size.height, in.tileHeight);
    Outputs out{.reflection = in.reflection, .hits = in.hits};
    SsrTileList& list = out.tiles;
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
            out.reflection = b.writeStorage(out.reflection);
            if (instrumented)
                out.hits = b.writeStorage(out.hits);
        },
        [&classify, normalMask = in.normalMask, out, params, across, down, instrumented](PassContext& ctx) {
            PassBindings bindings = ctx.bindPipeline(classify);
            bindings.bind("normalMaskTexture", normalMask)
                .bind("DispatchArguments", out.tiles.arguments)
                .bind("TileList", out.tiles.tiles)
                .bind("reflectionImage", out.reflection);
            if (instrumented)
                bindings.bind("hitImage", out.hits);
            bindings.pushConstants(params).commit();
            vkCmdDispatch(ctx.cmd(), across, down, 1);
        });
    return out;
}

} // namespace glint::passes
