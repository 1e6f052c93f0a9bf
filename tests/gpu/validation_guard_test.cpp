// The guard must itself be tested: these tests make Vulkan mistakes on purpose and check
// that the validation layer (with synchronization validation) reports them.
#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu_test.h"

using glint::testing::containsMessage;
using glint::testing::GpuTest;
using namespace glint::gpu;

TEST_F(GpuTest, GuardCatchesInvalidApiUsage) {
    provokeValidationError();
    const auto messages = takeValidationMessages();
    EXPECT_TRUE(containsMessage(messages, glint::testing::kProvokedValidationError))
        << formatMessages(messages);
}

TEST_F(GpuTest, GuardCatchesMissingBarrierWithSynchronizationValidation) {
    auto& ctx = context();
    Image image(ctx, {"hazard", VK_FORMAT_R8G8B8A8_UNORM, 16, 16, 1, 1,
                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    Buffer staging(ctx, 16 * 16 * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
    ComputePipeline pipeline(ctx, glint::testing::testShader("test_pattern.comp"));
    const uint32_t params[3] = {16, 16, 0};
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        cmdBarrier(cmd, ImageBarrierDesc{.image = image.handle(),
                                         .range = image.fullRange(),
                                         .dstStage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                         .dstAccess = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                         .newLayout = VK_IMAGE_LAYOUT_GENERAL});
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
        DescriptorWriter()
            .storageImage(0, image.view())
            .push(ctx, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout());
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), params);
        vkCmdDispatch(cmd, 2, 2, 1);
        // The copy reads what the dispatch wrote, with no barrier in between.
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {16, 16, 1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_GENERAL, staging.handle(), 1, &region);
    });
    const auto messages = takeValidationMessages();
    EXPECT_TRUE(containsMessage(messages, "SYNC-HAZARD-READ-AFTER-WRITE")) << formatMessages(messages);
}
