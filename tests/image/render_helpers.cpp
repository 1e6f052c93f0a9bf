#include "render_helpers.h"

#include "common/formats.h"
#include "common/scene_frame.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/compiler.h"
#include "graph/pass_context.h"
#include "io/image_convert.h"
#include "render_capture.h"
#include "scene/scene_gpu.h"

#include <algorithm>
#include <cstring>
#include <memory>

namespace glint::testing {
RenderResult renderScene(gpu::Context& ctx, const scene::Scene& scene, const RenderOptions& options) {
    const uint32_t width = options.width, height = options.height;
    scene::SceneGpu sceneGpu(ctx, scene);
    gpu::Buffer uniforms(ctx, sizeof(scene::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         gpu::MemoryUsage::Upload);
    RenderResult result;
    result.uniforms = scene::makeFrameUniforms(scene, width, height);
    uniforms.upload(&result.uniforms, sizeof(result.uniforms));
    gpu::Image output(ctx, {"output", passes::kOutputFormat, width, height, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    gpu::Buffer statistics(ctx, sizeof(passes::SsrStatistics), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           gpu::MemoryUsage::Readback);
    std::memset(statistics.mapped(), 0, sizeof(passes::SsrStatistics)); // unwritten stays zero, never garbage

    graph::RenderGraph graph({width, height});
    const auto frameUniforms =
        graph.importBuffer("frame-uniforms", uniforms, graph::ImportedState::hostWritten());
    const auto out = graph.importTexture("output", output, graph::ImportedState::leftForTransferRead());

    passes::SceneFrame sceneFrame(ctx);
    passes::SceneFrameRequest request;
    request.pipeline = options.pipeline;
    request.needNormals = options.capture;
    request.ssr = options.ssr;
    request.camera = passes::ssrCamera(result.uniforms);
    request.hizBuild = options.hizBuild;
    request.vignette = options.vignette;
    request.environment = options.environment;
    if (request.ssr) {
        request.ssr->instrument = request.ssr->instrument || options.capture;
        if (request.ssr->instrumented())
            request.ssrStatisticsReadback =
                graph.importBuffer("ssr-statistics-out", statistics, graph::ImportedState::readByHost());
    }
    const passes::SceneFrame::Outputs t =
        sceneFrame.addTo(graph, {.scene = &sceneGpu, .frameUniforms = frameUniforms, .output = out}, request);
    Capture captures[8];
    if (options.capture) {
        captures[0].add(ctx, graph, t.depth, passes::kDepthFormat, "depth-copy");
        captures[1].add(ctx, graph, t.normalMask, passes::kNormalMaskFormat, "normal-mask-copy");
        captures[2].add(ctx, graph, t.sceneColor, passes::kSceneColorFormat, "scene-color-copy");
        captures[7].add(ctx, graph, t.specular, passes::kSpecularFormat, "specular-copy");
        if (options.ssr) {
            captures[3].add(ctx, graph, t.shown, passes::kSceneColorFormat, "ssr-color-copy");
            captures[4].add(ctx, graph, t.ssr.hits, VK_FORMAT_R32G32B32A32_SFLOAT, "ssr-hits-copy");
            captures[6].add(ctx, graph, t.ssr.reflection, passes::kSceneColorFormat, "ssr-reflection-copy");
        }
        if (t.hiz.valid())
            captures[5].add(ctx, graph, t.hiz, passes::kHiZFormat, "hiz-copy",
                            graph::textureMips(graph.desc(), graph.desc().resources[t.hiz.id]));
    }
    std::optional<gpu::Buffer> tileArguments, tiles;
    if (options.capture && t.ssr.tiles.arguments.valid()) {
        const VkDeviceSize tileBytes = graph.desc().resources[t.ssr.tiles.tiles.id].buffer.size;
        tileArguments.emplace(ctx, sizeof(VkDispatchIndirectCommand), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              gpu::MemoryUsage::Readback);
        tiles.emplace(ctx, tileBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback);
        auto argumentsOut =
            graph.importBuffer("tile-arguments-out", *tileArguments, graph::ImportedState::readByHost());
        auto tilesOut = graph.importBuffer("tiles-out", *tiles, graph::ImportedState::readByHost());
        graph.addPass(
            "capture-tiles", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b) {
                b.read(t.ssr.tiles.arguments, graph::Access::TransferSrc);
                b.read(t.ssr.tiles.tiles, graph::Access::TransferSrc);
                argumentsOut = b.write(argumentsOut, graph::Access::TransferDst);
                tilesOut = b.write(tilesOut, graph::Access::TransferDst);
            },
            [from = t.ssr.tiles, argumentsOut, tilesOut, tileBytes](graph::PassContext& pc) {
                const VkBufferCopy arguments{0, 0, sizeof(VkDispatchIndirectCommand)}, list{0, 0, tileBytes};
                vkCmdCopyBuffer(pc.cmd(), pc.buffer(from.arguments), pc.buffer(argumentsOut), 1, &arguments);
                vkCmdCopyBuffer(pc.cmd(), pc.buffer(from.tiles), pc.buffer(tilesOut), 1, &list);
            });
    }
    graph::GraphExecutor executor(ctx);
    executor.execute(graph);
    result.timings = executor.timings();
    if (tileArguments) {
        const auto* arguments = static_cast<const VkDispatchIndirectCommand*>(tileArguments->mapped());
        result.tileArgumentsX = arguments->x;
        const auto* listed = static_cast<const uint32_t*>(tiles->mapped());
        const std::size_t capacity = tiles->size() / sizeof(uint32_t);
        result.tiles.assign(listed, listed + std::min<std::size_t>(arguments->x, capacity));
    }
    result.image =
        io::toRgba8(gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT));
    result.depth = captures[0].read(ctx);
    result.normalMask = captures[1].read(ctx);
    result.sceneColor = captures[2].read(ctx);
    result.ssrColor = captures[3].read(ctx);
    result.hits = captures[4].read(ctx);
    result.ssrReflection = captures[6].read(ctx);
    result.specular = captures[7].read(ctx);
    if (captures[5].image)
        for (uint32_t m = 0; m < captures[5].mips; ++m)
            result.hizLevels.push_back(captures[5].read(ctx, m));
    std::memcpy(&result.statistics, statistics.mapped(), sizeof(result.statistics));
    return result;
}

} // namespace glint::testing
