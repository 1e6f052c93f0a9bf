#include "render_helpers.h"

#include "common/formats.h"
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
#include "gbuffer/gbuffer_pass.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/pass_context.h"
#include "io/image_convert.h"
#include "lighting/lighting_pass.h"
#include "normal_mask/normal_mask_pass.h"
#include "scene/scene_gpu.h"

#include <cstring>
#include <memory>

namespace glint::testing {
namespace {

graph::ImportedState leaveForTransfer() {
    graph::ImportedState s;
    s.hasContent = false;
    s.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    s.finalAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
    return s;
}

// Copies a graph texture into an imported image so the test can read it afterwards.
struct Capture {
    std::unique_ptr<gpu::Image> image;
    void add(gpu::Context& ctx, graph::RenderGraph& graph, graph::TextureHandle source, VkFormat format,
             const std::string& name) {
        const graph::Extent e = graph.desc().outputExtent;
        image = std::make_unique<gpu::Image>(
            ctx, gpu::ImageDesc{name, format, e.width, e.height, 1, 1,
                                VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
        auto target = graph.importTexture(name, *image, leaveForTransfer());
        graph.addPass(
            "capture-" + name, graph::PassKind::Transfer,
            [&](graph::PassBuilder& b) {
                b.copySource(source);
                target = b.copyDestination(target);
            },
            [source, target, e, format](graph::PassContext& pc) {
                VkImageCopy region{};
                const VkImageAspectFlags aspect =
                    format == VK_FORMAT_D32_SFLOAT ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
                region.srcSubresource = region.dstSubresource = {aspect, 0, 0, 1};
                region.extent = {e.width, e.height, 1};
                vkCmdCopyImage(pc.cmd(), pc.image(source).handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               pc.image(target).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            });
    }
    gpu::HostImage read(gpu::Context& ctx) const {
        if (!image)
            return {};
        return gpu::readImage(ctx, *image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    }
};

} // namespace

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

    graph::RenderGraph graph({width, height});
    graph::ImportedState hostWritten;
    hostWritten.initialStage = VK_PIPELINE_STAGE_2_HOST_BIT;
    hostWritten.initialAccess = VK_ACCESS_2_HOST_WRITE_BIT;
    graph::ImportedState hostRead;
    hostRead.finalStage = VK_PIPELINE_STAGE_2_HOST_BIT;
    hostRead.finalAccess = VK_ACCESS_2_HOST_READ_BIT;
    const auto frameUniforms = graph.importBuffer("frame-uniforms", uniforms, hostWritten);
    const auto out = graph.importTexture("output", output, leaveForTransfer());

    const passes::CompositePass composite(ctx);
    const passes::GBufferPass gbuffer(ctx);
    const passes::LightingPass lighting(ctx);
    const passes::ForwardPass forward(ctx);
    const passes::NormalMaskPass normalMaskPass(ctx);
    passes::SsrPass ssr(ctx);
    const passes::SceneInputs sceneInputs{sceneGpu, frameUniforms};

    graph::TextureHandle color, depth, normalMask;
    if (options.pipeline == Pipeline::Deferred) {
        const auto g = gbuffer.addTo(graph, sceneInputs);
        color = lighting.addTo(graph, {g.albedo, g.material, g.normalMask, g.depth, frameUniforms});
        depth = g.depth;
        normalMask = g.normalMask;
    } else {
        const auto f = forward.addTo(graph, sceneInputs);
        color = f.color;
        depth = f.depth;
        if (options.ssr || options.capture)
            normalMask = normalMaskPass.addTo(graph, sceneInputs, f.depth);
    }
    graph::TextureHandle shown = color;
    passes::SsrOutputs ssrOut;
    if (options.ssr) {
        passes::SsrSettings settings = *options.ssr;
        settings.instrument = settings.instrument || options.capture;
        const auto readback = settings.instrument
                                  ? graph.importBuffer("ssr-statistics-out", statistics, hostRead)
                                  : graph::BufferHandle{};
        ssrOut = ssr.addTo(graph, {color, depth, normalMask, frameUniforms, readback}, settings);
        shown = ssrOut.color;
    }
    composite.addTo(graph, shown, out);
    Capture captures[5];
    if (options.capture) {
        captures[0].add(ctx, graph, depth, passes::kDepthFormat, "depth-copy");
        captures[1].add(ctx, graph, normalMask, passes::kNormalMaskFormat, "normal-mask-copy");
        captures[2].add(ctx, graph, color, passes::kSceneColorFormat, "scene-color-copy");
        if (options.ssr) {
            captures[3].add(ctx, graph, shown, passes::kSceneColorFormat, "ssr-color-copy");
            captures[4].add(ctx, graph, ssrOut.hits, VK_FORMAT_R32G32B32A32_SFLOAT, "ssr-hits-copy");
        }
    }
    graph::GraphExecutor executor(ctx);
    executor.execute(graph);
    result.timings = executor.timings();
    result.image =
        io::toRgba8(gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT));
    result.depth = captures[0].read(ctx);
    result.normalMask = captures[1].read(ctx);
    result.sceneColor = captures[2].read(ctx);
    result.ssrColor = captures[3].read(ctx);
    result.hits = captures[4].read(ctx);
    std::memcpy(&result.statistics, statistics.mapped(), sizeof(result.statistics));
    return result;
}

} // namespace glint::testing
