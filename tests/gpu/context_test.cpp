#include "gpu/shader_library.h"
#include "gpu_test.h"

using glint::testing::GpuTest;

TEST_F(GpuTest, CreatesLavapipeDeviceWithValidation) {
    auto& ctx = context();
    EXPECT_NE(ctx.device(), VK_NULL_HANDLE);
    EXPECT_TRUE(ctx.validationEnabled());
    // Tests pin VK_DRIVER_FILES to lavapipe so other drivers on the machine cannot interfere.
    EXPECT_NE(ctx.deviceName().find("llvmpipe"), std::string::npos) << ctx.deviceName();
    EXPECT_GE(ctx.properties().apiVersion, VK_API_VERSION_1_3);
    EXPECT_NE(ctx.cmdPushDescriptorSet, nullptr);
    EXPECT_FALSE(ctx.driverDescription().empty());
}

TEST(ShaderLibrary, EmbedsEveryShaderAndNamesUnknownOnes) {
    EXPECT_FALSE(glint::gpu::embeddedShader("ssr.comp").empty());
    EXPECT_EQ(glint::gpu::embeddedShader("ssr.comp")[0], 0x07230203u); // SPIR-V magic
    try {
        glint::gpu::embeddedShader("nope.comp");
        FAIL() << "expected an error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("unknown shader 'nope.comp' in shader library 'glint'"),
                  std::string::npos);
        EXPECT_NE(std::string(e.what()).find("ssr.comp"), std::string::npos);
    }
}

// Each library has its own registry: the tests' shaders are not glint's, and glint's are
// still all there next to them.
TEST(ShaderLibrary, LibrariesAreSeparate) {
    const auto names = glint::gpu::embeddedShaderNames();
    for (std::string_view n : names)
        EXPECT_NE(n.substr(0, 5), "test_") << "test-only shader in glint's library: " << n;
    EXPECT_EQ(glint::testing::testShader("test_pattern.comp")[0], 0x07230203u);
    EXPECT_THROW(glint::gpu::embeddedShader("test_pattern.comp"), std::exception);
}
