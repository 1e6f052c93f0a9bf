// A real validation error from the layer (an invalid vkCreateBuffer on lavapipe)
// reaches the exit code the samples and glint-bench return after a run.
#include "exit_codes.h"
#include "gpu_test.h"
#include "run_outcome.h"

using glint::testing::containsMessage;
using glint::testing::GpuTest;
using glint::testing::kProvokedValidationError;

TEST_F(GpuTest, ValidationErrorDuringARunGivesExitThree) {
    EXPECT_EQ(glint::cli::exitCodeAfterRun("test", context().validationLog()), glint::cli::kExitOk);
    provokeValidationError();
    EXPECT_EQ(glint::cli::exitCodeAfterRun("test", context().validationLog()), glint::cli::kExitValidation);
    EXPECT_TRUE(containsMessage(takeValidationMessages(), kProvokedValidationError));
}
