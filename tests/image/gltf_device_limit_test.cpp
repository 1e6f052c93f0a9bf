// A texture larger than the device allows is refused before any Vulkan call (issue 15): the
// validation guard of GpuTest fails the test if vkCreateImage was reached with it.
#include "core/error.h"
#include "gpu_test.h"
#include "scene/builtin_scenes.h"
#include "scene/scene_gpu.h"

using namespace glint;
using glint::testing::GpuTest;

TEST_F(GpuTest, TextureOverTheDeviceLimitIsRejectedBeforeVulkan) {
    scene::Scene s = scene::makeTempleScene();
    s.name = "huge.gltf";
    const uint32_t limit = context().properties().limits.maxImageDimension2D;
    // One row of limit + 1 texels: cheap to hold, but over the limit.
    s.textures.push_back({"wide", limit + 1, 1, std::vector<uint8_t>(std::size_t(limit + 1) * 4, 255)});
    try {
        scene::SceneGpu gpu(context(), s);
        FAIL() << "the oversized texture was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("scene 'huge.gltf': texture " + std::to_string(s.textures.size() - 1) +
                               " 'wide' is " + std::to_string(limit + 1) +
                               "x1, outside this device's maxImageDimension2D (" + std::to_string(limit) +
                               ")"),
                  std::string::npos)
            << message;
    }
}
