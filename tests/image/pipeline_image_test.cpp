// Image tests of the two pipelines on lavapipe at 320x180 (validation on).
#include "gltf_fixtures.h"
#include "golden_image.h"
#include "gpu_test.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::Pipeline;

namespace {
constexpr uint32_t kW = 320, kH = 180;

glint::testing::RenderResult render(glint::gpu::Context& ctx, const scene::Scene& s, Pipeline p) {
    glint::testing::RenderOptions o;
    o.pipeline = p;
    o.width = kW;
    o.height = kH;
    return glint::testing::renderScene(ctx, s, o);
}
} // namespace

TEST_F(GpuTest, DeferredTempleMatchesGolden) {
    const auto r = render(context(), scene::makeTempleScene(), Pipeline::Deferred);
    EXPECT_EQ(r.timings.size(), 3u);
    glint::testing::expectImageMatchesGolden("temple_deferred", r.image);
}

TEST_F(GpuTest, ForwardTempleMatchesGolden) {
    const auto r = render(context(), scene::makeTempleScene(), Pipeline::Forward);
    EXPECT_EQ(r.timings.size(), 2u);
    glint::testing::expectImageMatchesGolden("temple_forward", r.image);
}

TEST_F(GpuTest, DeferredAndForwardAgree) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto deferred = render(context(), temple, Pipeline::Deferred);
    const auto forward = render(context(), temple, Pipeline::Forward);
    glint::testing::expectImagesAgree("temple_deferred_vs_forward", deferred.image, forward.image);
}

TEST_F(GpuTest, TempleShowsTempleSphereAndFloor) {
    // Guards against a silently wrong image that a regenerated golden would hide.
    const auto r = render(context(), scene::makeTempleScene(), Pipeline::Deferred);
    const uint8_t* sky = r.image.at(kW / 2, 5);
    const uint8_t* sphere = r.image.at(218, 100);
    const uint8_t* column = r.image.at(142, 75);
    const uint8_t* floor = r.image.at(kW / 2, kH - 5);
    EXPECT_GT(sphere[0], sphere[2] + 20) << "the gold sphere is warm";
    EXPECT_GT(column[0], 120) << "the stone columns are bright";
    EXPECT_GT(floor[2], floor[0] + 10) << "the polished floor reflects the blue sky (environment specular)";
    EXPECT_LT(floor[0], 160) << "the floor stone itself is dark";
    EXPECT_NE(sky[2], floor[2]);
}

TEST_F(GpuTest, GltfTexturedCubeShowsItsTexture) {
    const std::string dir = glint::testing::testFolder("gltf_cube");
    for (const char* file : {"cube.gltf", "cube.glb"}) {
        SCOPED_TRACE(file);
        const std::string path = dir + "/" + file;
        glint::testing::writeModel(glint::testing::texturedCubeModel(), path);
        const scene::Scene cube = scene::loadGltf(path);
        ASSERT_EQ(cube.textures.size(), 1u);
        const auto r = render(context(), cube, Pipeline::Deferred);
        std::size_t red = 0, blue = 0;
        for (uint32_t y = kH / 4; y < 3 * kH / 4; ++y)
            for (uint32_t x = kW / 4; x < 3 * kW / 4; ++x) {
                const uint8_t* p = r.image.at(x, y);
                red += p[0] > 100 && p[2] < 60;
                blue += p[2] > 100 && p[0] < 60;
            }
        EXPECT_GT(red, 800u) << "checkerboard red squares visible";
        EXPECT_GT(blue, 800u) << "checkerboard blue squares visible";
        glint::testing::expectImageMatchesGolden("gltf_cube", r.image);
    }
}
