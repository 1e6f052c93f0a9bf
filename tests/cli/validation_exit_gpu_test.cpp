// A real validation error from the layer (an invalid vkCreateBuffer on lavapipe)
// reaches the exit code the samples and glint-bench return after a run.
#include "exit_codes.h"
#include "gpu_test.h"
#include "run_outcome.h"

using glint::testing::containsMessage;
using glint::testing::GpuTest;

TEST_F(GpuTest, ValidationErrorDuringARunGivesExitThree) {
    EXPECT_EQ(glint::cli::exitCodeAfterRun("test", context().validationLog()), glint::cli::kExitOk);
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0; // invalid: VUID-VkBufferCreateInfo-size-00912
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    vkCreateBuffer(context().device(), &info, nullptr, &buffer);
    if (buffer)
        vkDestroyBuffer(context().device(), buffer, nullptr);
    EXPECT_EQ(glint::cli::exitCodeAfterRun("test", context().validationLog()), glint::cli::kExitValidation);
    EXPECT_TRUE(containsMessage(takeValidationMessages(), "VUID-VkBufferCreateInfo-size-00912"));
}
