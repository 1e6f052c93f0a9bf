#include "gpu/barrier.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu_test.h"

using glint::testing::GpuTest;
using namespace glint::gpu;

namespace {

struct PatternParams {
    uint32_t width, height, seed;
};

// Test-only helper: this test exercises the device layer below the render graph, so it
// places its own two barriers. Graph passes never do this.
void transition(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 src, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dst,
                VkAccessFlags2 dstAccess) {
    cmdBarrier(cmd, ImageBarrierDesc{.image = image,
                                     .range = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1},
                                     .srcStage = src,
                                     .srcAccess = srcAccess,
                                     .dstStage = dst,
                                     .dstAccess = dstAccess,
                                     .oldLayout = from,
                                     .newLayout = to});
}

} // namespace

TEST_F(GpuTest, ComputeShaderWritesExactPattern) {
    auto& ctx = context();
    const PatternParams params{67, 45, 11}; // odd sizes: partial workgroups must be handled
    Image image(ctx, {"pattern", VK_FORMAT_R8G8B8A8_UNORM, params.width, params.height, 1, 1,
                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    ComputePipeline pipeline(ctx, glint::testing::testShader("test_pattern.comp"));
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        transition(cmd, image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                   VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        DescriptorWriter()
            .storageImage(0, image.view())
            .push(ctx, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout());
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, (params.width + 7) / 8, (params.height + 7) / 8, 1);
    });
    const HostImage pixels =
        readImage(ctx, image, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    ASSERT_EQ(pixels.width, params.width);
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < params.height; ++y)
        for (uint32_t x = 0; x < params.width; ++x) {
            const uint8_t* t = pixels.texel<uint8_t>(x, y);
            const uint8_t expect[4] = {uint8_t((x * 7 + params.seed) & 255), uint8_t((y * 13) & 255),
                                       uint8_t((x ^ y) & 255), 255};
            for (int c = 0; c < 4; ++c)
                wrong += t[c] != expect[c];
        }
    EXPECT_EQ(wrong, 0u);
}
