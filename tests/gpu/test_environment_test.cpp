// The environment a GPU test process runs in (cmake/GlintTesting.cmake): each variable the
// tests rely on is there with its value. Without this a test that lost the environment still
// passes on a machine whose only Vulkan driver is lavapipe; elsewhere it would run on another
// driver, with another thread count, and the samples it starts would run without validation.
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>

namespace {

std::string env(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "<not set>";
}

} // namespace

TEST(TestEnvironment, PinsLavapipeValidationAndThreads) {
    EXPECT_EQ(env("VK_DRIVER_FILES"), GLINT_LAVAPIPE_ICD);
    EXPECT_EQ(env("VK_ICD_FILENAMES"), GLINT_LAVAPIPE_ICD);
    EXPECT_EQ(env("GLINT_VALIDATION"), "1");
    EXPECT_EQ(env("LP_NUM_THREADS"), "2");
}
