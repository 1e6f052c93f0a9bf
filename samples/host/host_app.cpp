#include "host_app.h"

#include "exit_codes.h"
#include "glint_post.h"
#include "gpu/context.h"
#include "host_forward.h"
#include "host_frames.h"
#include "io/png.h"
#include "scene/builtin_scenes.h"
#include "scene/frame_uniforms.h"

#include <cstdio>
#include <cstring>

namespace glint::host {
namespace {

// The host's frame constants: the scene's camera and light, with the projection flipped
// (z' = w - z) when it renders reversed-Z.
scene::FrameUniforms frameUniforms(const scene::Scene& scene, uint32_t width, uint32_t height,
                                   bool reversedZ) {
    scene::FrameUniforms u = scene::makeFrameUniforms(scene, width, height);
    if (reversedZ) {
        glm::mat4 flip(1.0f);
        flip[2][2] = -1.0f;
        flip[3][2] = 1.0f;
        u.projection = flip * u.projection;
        u.viewProjection = u.projection * u.view;
        u.inverseViewProjection = glm::inverse(u.viewProjection);
        u.inverseProjection = glm::inverse(u.projection);
    }
    return u;
}

// SSR's camera in glint's pass terms, from the host's own frame constants.
passes::SsrCamera ssrCamera(const scene::FrameUniforms& u, uint32_t width, uint32_t height, bool reversedZ) {
    passes::SsrCamera c;
    c.view = u.view;
    c.projection = u.projection;
    c.width = width;
    c.height = height;
    c.depth = reversedZ ? passes::DepthConvention::Reversed : passes::DepthConvention::Standard;
    c.lightDirection = u.lightDirection;
    c.lightColor = u.lightColor;
    return c;
}

// After glint's record(): glint left the output in TRANSFER_SRC_OPTIMAL after a COPY-stage
// barrier (its import's final state), so the host copies it and makes the copy host-visible.
void copyOut(VkCommandBuffer cmd, const HostImage& output, const HostBuffer& readback) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {output.width, output.height, 1};
    vkCmdCopyImageToBuffer(cmd, output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &region);
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dep);
}

// After the host's wait on every fence, so the last frame's timestamps are ready.
void printTimings(graph::GraphExecutor& executor) {
    executor.collectTimings();
    std::printf("glint passes (GPU time of the last frame; CPU time on a CPU device):\n");
    for (const graph::PassTiming& t : executor.timings())
        std::printf("  %-16s %9.3f ms\n", t.name.c_str(), t.milliseconds);
}

} // namespace

int runHost(const HostOptions& options) {
    const uint32_t w = options.width, h = options.height;
    HostVulkan vulkan(options.validation);
    scene::Scene scene = scene::makeTempleScene(); // CPU data only; the host uploads it itself
    if (options.camera)
        samples::placeCamera(scene, *options.camera);
    const HostScene hostScene(vulkan.physicalDevice(), vulkan.device(), scene);
    const HostTargets targets(vulkan.physicalDevice(), vulkan.device(), w, h, options.depthFormat,
                              options.reversedZ);
    HostForward forward(vulkan, targets, kFramesInFlight);
    HostBuffer readback = createHostBuffer(vulkan.physicalDevice(), vulkan.device(), VkDeviceSize(w) * h * 4,
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT);

    gpu::Context glint(vulkan.glintDevice()); // non-owning; throws naming every missing feature/extension
    GlintPost post(glint, kFramesInFlight);   // GraphExecutor(glint, 2), HiZPass, SsrPass, CompositePass
    passes::SsrSettings settings;
    settings.tracer = options.tracer;
    const scene::FrameUniforms uniforms = frameUniforms(scene, w, h, options.reversedZ);
    const passes::SsrCamera camera = ssrCamera(uniforms, w, h, options.reversedZ);
    {
        HostFrames frames(vulkan.device(), vulkan.queue(), vulkan.queueFamily(), kFramesInFlight);
        for (uint32_t f = 0; f < options.frames; ++f) {
            const uint32_t slot = f % frames.slots();
            VkCommandBuffer cmd = frames.begin(slot); // waits for the frame that last used the slot
            forward.record(cmd, slot, targets, hostScene, uniforms); // the host's own barriers and draws
            post.record(cmd, slot, targets, camera, settings);       // glint's passes (glint_post.cpp)
            if (f + 1 == options.frames)
                copyOut(cmd, targets.output, readback);
            frames.submit(slot); // vkQueueSubmit2 with the slot's fence
        }
        frames.waitAll();
    } // HostFrames waits for the device before it frees the command buffers
    io::Rgba8Image image{w, h, std::vector<uint8_t>(std::size_t(w) * h * 4)};
    std::memcpy(image.pixels.data(), readback.mapped, image.pixels.size());
    destroyBuffer(vulkan.device(), readback);
    io::writePng(options.out, image);

    std::printf("device: %s\n", vulkan.deviceName().c_str());
    std::printf("rendered %u frame(s) at %ux%u, %u in flight, depth %s%s, ssr %s\n", options.frames, w, h,
                kFramesInFlight, options.depthFormat == VK_FORMAT_D32_SFLOAT ? "d32" : "d24s8",
                options.reversedZ ? " reversed-Z" : "", passes::tracerName(options.tracer));
    printTimings(post.executor());
    std::printf("validation: %s, %zu message(s)\n", options.validation ? "on" : "off",
                vulkan.validationMessages());
    std::printf("wrote %s\n", options.out.c_str());
    if (vulkan.validationMessages() > 0) {
        std::fprintf(stderr, "glint-host: the validation layer reported %zu warning(s)/error(s)\n",
                     vulkan.validationMessages());
        return cli::kExitValidation;
    }
    return cli::kExitOk;
}

} // namespace glint::host
