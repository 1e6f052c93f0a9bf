#include "render_helpers.h"

#include "common/formats.h"
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
#include "gbuffer/gbuffer_pass.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "gpu/readback.h"
#include "graph/executor.h"
#include "io/image_convert.h"
#include "lighting/lighting_pass.h"
#include "scene/frame_uniforms.h"
#include "scene/scene_gpu.h"

namespace glint::testing {

RenderResult renderScene(gpu::Context& ctx, const scene::Scene& scene, Pipeline pipeline, uint32_t width,
                         uint32_t height) {
    scene::SceneGpu sceneGpu(ctx, scene);
    gpu::Buffer uniforms(ctx, sizeof(scene::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         gpu::MemoryUsage::Upload);
    const scene::FrameUniforms u = scene::makeFrameUniforms(scene, width, height);
    uniforms.upload(&u, sizeof(u));
    gpu::Image output(ctx, {"output", passes::kOutputFormat, width, height, 1, 1,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});

    graph::RenderGraph graph({width, height});
    graph::ImportedState uniformState;
    uniformState.initialStage = VK_PIPELINE_STAGE_2_HOST_BIT;
    uniformState.initialAccess = VK_ACCESS_2_HOST_WRITE_BIT;
    graph::ImportedState outputState;
    outputState.hasContent = false;
    outputState.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    outputState.finalStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    outputState.finalAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
    const auto frameUniforms = graph.importBuffer("frame-uniforms", uniforms, uniformState);
    const auto out = graph.importTexture("output", output, outputState);

    const passes::CompositePass composite(ctx);
    const passes::GBufferPass gbuffer(ctx);
    const passes::LightingPass lighting(ctx);
    const passes::ForwardPass forward(ctx);
    if (pipeline == Pipeline::Deferred) {
        const auto g = gbuffer.addTo(graph, {sceneGpu, frameUniforms});
        const auto color =
            lighting.addTo(graph, {g.albedo, g.material, g.normalMask, g.depth, frameUniforms});
        composite.addTo(graph, color, out);
    } else {
        const auto f = forward.addTo(graph, {sceneGpu, frameUniforms});
        composite.addTo(graph, f.color, out);
    }
    graph::GraphExecutor executor(ctx);
    executor.execute(graph);
    RenderResult result;
    result.passCount = executor.timings().size();
    result.image =
        io::toRgba8(gpu::readImage(ctx, output, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT));
    return result;
}

} // namespace glint::testing
