// glint-hello: the smallest real image through the engine: one triangle rendered with
// dynamic rendering on the chosen device, read back and written as PNG.
#include "core/error.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "io/image_convert.h"

#include <cstdio>
#include <cstring>
#include <string>

using namespace glint;

int main(int argc, char** argv) {
    std::string out = "glint-hello.png";
    gpu::ContextOptions options;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!std::strcmp(argv[i], "--device") && i + 1 < argc)
            options.deviceFilter = argv[++i];
        else {
            std::fprintf(stderr, "usage: glint-hello [--out FILE.png] [--device NAME]\n");
            return 2;
        }
    }
    try {
        gpu::Context ctx(options);
        const uint32_t w = 320, h = 180;
        gpu::Image target(ctx, {"hello-color", VK_FORMAT_R8G8B8A8_UNORM, w, h, 1, 1,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
        gpu::GraphicsPipelineDesc desc;
        desc.vertexShader = "hello_triangle.vert";
        desc.fragmentShader = "hello_triangle.frag";
        desc.colorFormats = {VK_FORMAT_R8G8B8A8_UNORM};
        gpu::GraphicsPipeline pipeline(ctx, desc);

        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
            b.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
            b.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
            b.newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            b.image = target.handle();
            b.subresourceRange = target.fullRange();
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.imageMemoryBarrierCount = 1;
            dep.pImageMemoryBarriers = &b;
            vkCmdPipelineBarrier2(cmd, &dep);

            VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            color.imageView = target.view();
            color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            color.clearValue.color = {{0.05f, 0.05f, 0.08f, 1.0f}};
            VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
            info.renderArea = {{0, 0}, {w, h}};
            info.layerCount = 1;
            info.colorAttachmentCount = 1;
            info.pColorAttachments = &color;
            vkCmdBeginRendering(cmd, &info);
            VkViewport viewport{0, 0, float(w), float(h), 0, 1};
            VkRect2D scissor{{0, 0}, {w, h}};
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
            vkCmdDraw(cmd, 3, 1, 0, 0);
            vkCmdEndRendering(cmd);
        });
        const auto pixels = gpu::readImage(ctx, target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        io::writePng(out, io::toRgba8(pixels));
        std::printf("device: %s\nwrote %s (%ux%u)\n", ctx.deviceName().c_str(), out.c_str(), w, h);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-hello: %s\n", e.what());
        return 1;
    }
    return 0;
}
