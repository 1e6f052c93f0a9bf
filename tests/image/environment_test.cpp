// HDR environment maps (passes/common/environment_map): what the bake makes from maps
// whose answer is known, and what shading makes of it. All maps are written by the tests.
#include "common/environment_map.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "scene/mesh_builders.h"

#include <cmath>
#include <glm/gtc/packing.hpp>

namespace glint::testing {
namespace {

using EnvironmentTest = GpuTest;

io::HdrImage constantMap(uint32_t width, uint32_t height, glm::vec3 radiance) {
    io::HdrImage image{width, height, {}};
    for (std::size_t i = 0, n = std::size_t(width) * height; i < n; ++i)
        image.rgb.insert(image.rgb.end(), {radiance.r, radiance.g, radiance.b});
    return image;
}

// Upper hemisphere `sky`, lower `ground` (rows above / below the equator).
io::HdrImage twoHemispheres(uint32_t width, uint32_t height, glm::vec3 sky, glm::vec3 ground) {
    io::HdrImage image = constantMap(width, height, ground);
    for (uint32_t y = 0; y < height / 2; ++y)
        for (uint32_t x = 0; x < width; ++x)
            std::copy(&sky.r, &sky.r + 3, image.at(x, y));
    return image;
}

glm::vec3 texel(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    const uint16_t* t = image.texel<uint16_t>(x, y);
    return {glm::unpackHalf1x16(t[0]), glm::unpackHalf1x16(t[1]), glm::unpackHalf1x16(t[2])};
}

gpu::HostImage readBaked(gpu::Context& context, const gpu::Image& image, uint32_t mip = 0) {
    return gpu::readImage(context, image, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, mip);
}

float maxDifference(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

TEST_F(EnvironmentTest, ConstantMapStaysConstantInEveryMip) {
    const glm::vec3 radiance(0.5f, 0.25f, 2.0f);
    const passes::EnvironmentMap map(context(), constantMap(48, 24, radiance), "constant.hdr");
    ASSERT_EQ(map.specular().desc().mipLevels, passes::kEnvironmentSpecularLevels);
    std::vector<std::pair<std::string, gpu::HostImage>> images;
    for (uint32_t mip = 0; mip < map.radiance().desc().mipLevels; ++mip)
        images.emplace_back("radiance mip " + std::to_string(mip), readBaked(context(), map.radiance(), mip));
    for (uint32_t mip = 0; mip < passes::kEnvironmentSpecularLevels; ++mip)
        images.emplace_back("specular mip " + std::to_string(mip), readBaked(context(), map.specular(), mip));
    images.emplace_back("irradiance", readBaked(context(), map.irradiance()));
    for (const auto& [name, image] : images) {
        float worst = 0.0f;
        for (uint32_t y = 0; y < image.height; ++y)
            for (uint32_t x = 0; x < image.width; ++x)
                worst = std::max(worst, maxDifference(texel(image, x, y), radiance));
        EXPECT_LE(worst, 2e-3f) << name << " (" << image.width << "x" << image.height << ")";
    }
}

TEST_F(EnvironmentTest, IrradianceOfTwoHemispheresFollowsTheCosineLaw) {
    // A normal tilted theta from the zenith sees sky over (1 + cos theta) / 2 of its
    // cosine-weighted hemisphere and ground over the rest.
    const glm::vec3 sky(2.0f, 1.0f, 0.5f), ground(0.0f, 0.25f, 1.0f);
    const passes::EnvironmentMap map(context(), twoHemispheres(128, 64, sky, ground), "hemispheres.hdr");
    const gpu::HostImage irradiance = readBaked(context(), map.irradiance());
    float worst = 0.0f;
    for (uint32_t y = 0; y < irradiance.height; ++y) {
        const float cosTheta = std::cos((float(y) + 0.5f) / float(irradiance.height) * 3.14159265f);
        const glm::vec3 expected = sky * (1.0f + cosTheta) * 0.5f + ground * (1.0f - cosTheta) * 0.5f;
        for (uint32_t x = 0; x < irradiance.width; ++x)
            worst = std::max(worst, maxDifference(texel(irradiance, x, y), expected));
    }
    std::printf("irradiance vs the cosine law: worst %.4f (sky - ground up to 2)\n", worst);
    EXPECT_LE(worst, 0.04f) << "of a sky-ground difference of 2"; // sampling noise, the equator's filtering
    // The sharpest specular level keeps the hemispheres apart; the roughest blends them.
    const gpu::HostImage sharp = readBaked(context(), map.specular(), 0);
    EXPECT_LE(maxDifference(texel(sharp, 3, 2), sky), 2e-3f);
    EXPECT_LE(maxDifference(texel(sharp, 3, sharp.height - 3), ground), 2e-3f);
    const gpu::HostImage rough = readBaked(context(), map.specular(), passes::kEnvironmentSpecularLevels - 1);
    // Rows mirror each other about the horizon: together they hold sky + ground.
    const glm::vec3 top = texel(rough, 0, 0), bottom = texel(rough, 0, rough.height - 1);
    EXPECT_LE(maxDifference(top + bottom, sky + ground), 0.05f);
    EXPECT_LT(top.r, 0.9f * sky.r) << "roughness 1 blends the hemispheres";
}

// A floor of grey Lambertian stone (albedo 0.5, F0 0.04) under a constant sky, no light.
scene::Scene greyFloor() {
    scene::Scene s;
    s.name = "grey-floor";
    s.materials = {{"grey", {0.5f, 0.5f, 0.5f, 1.0f}, -1, 0.0f, 0.6f, 0.0f}};
    s.meshes.push_back(scene::makePlane(20.0f, 0));
    s.instances.push_back({0, glm::mat4(1.0f)});
    s.camera.position = {0.0f, 2.0f, 6.0f};
    s.camera.target = {0.0f, 0.0f, -2.0f};
    s.light.intensity = 0.0f;
    return s;
}

TEST_F(EnvironmentTest, ConstantEnvironmentGivesTheKnownLitColour) {
    // Split sum under a constant radiance L: specular W * L and diffuse (1 - W) * albedo * L,
    // W the specular weight the pass writes for SSR. The background shows L.
    const glm::vec3 radiance(1.0f, 0.5f, 0.25f);
    const passes::EnvironmentMap map(context(), constantMap(64, 32, radiance), "constant.hdr");
    for (const Pipeline pipeline : {Pipeline::Deferred, Pipeline::Forward}) {
        RenderOptions options;
        options.pipeline = pipeline;
        options.width = 160;
        options.height = 90;
        options.capture = true;
        options.environment = &map;
        const RenderResult r = renderScene(context(), greyFloor(), options);
        const char* name = pipeline == Pipeline::Deferred ? "deferred" : "forward";
        uint32_t floor = 0, sky = 0;
        float worst = 0.0f;
        for (uint32_t y = 0; y < options.height; ++y)
            for (uint32_t x = 0; x < options.width; ++x) {
                const glm::vec3 color = texel(r.sceneColor, x, y);
                const glm::vec3 weight = texel(r.specular, x, y);
                const bool background = *r.depth.texel<float>(x, y) >= 1.0f;
                const glm::vec3 expected =
                    background ? radiance : weight * radiance + (1.0f - weight) * 0.5f * radiance;
                worst = std::max(worst, maxDifference(color, expected) / radiance.r);
                (background ? sky : floor) += 1;
            }
        EXPECT_GT(floor, 1000u) << name;
        EXPECT_GT(sky, 1000u) << name;
        std::printf("%s: worst relative error %.4f over %u floor and %u sky pixels\n", name, worst, floor,
                    sky);
        // The G-buffer stores albedo as 8-bit sRGB: 0.5 comes back as 0.498..0.503.
        EXPECT_LE(worst, 6e-3f) << name;
    }
}

TEST_F(EnvironmentTest, DeferredAndForwardAgreeWithAMap) {
    const passes::EnvironmentMap map(
        context(), twoHemispheres(64, 32, {1.5f, 1.2f, 1.0f}, {0.1f, 0.1f, 0.2f}), "hemispheres.hdr");
    RenderOptions options;
    options.environment = &map;
    options.ssr = passes::SsrSettings{};
    const RenderResult deferred = renderScene(context(), scene::makeTempleScene(), options);
    options.pipeline = Pipeline::Forward;
    const RenderResult forward = renderScene(context(), scene::makeTempleScene(), options);
    const RenderResult procedural = renderScene(context(), scene::makeTempleScene(), RenderOptions{});
    std::size_t differing = 0, fromProcedural = 0;
    for (std::size_t i = 0; i < deferred.image.pixels.size(); i += 4) {
        int d = 0, p = 0;
        for (int c = 0; c < 3; ++c) {
            d = std::max(d, std::abs(int(deferred.image.pixels[i + c]) - int(forward.image.pixels[i + c])));
            p = std::max(p,
                         std::abs(int(deferred.image.pixels[i + c]) - int(procedural.image.pixels[i + c])));
        }
        differing += d > 2;
        fromProcedural += p > 8;
    }
    const std::size_t pixels = deferred.image.pixels.size() / 4;
    EXPECT_LE(differing, pixels / 200) << "deferred and forward differ in " << differing << " of " << pixels;
    EXPECT_GE(fromProcedural, pixels / 2) << "the map changed only " << fromProcedural << " pixels";
}

TEST_F(EnvironmentTest, SsrCompositeReplacesTheMapsSpecularTerm) {
    // Under a constant map L the composite must give scene + c * W * (reflection - L):
    // the term it takes out is the map's, not the procedural sky's.
    const glm::vec3 radiance(2.0f, 0.1f, 0.1f);
    const passes::EnvironmentMap map(context(), constantMap(64, 32, radiance), "red.hdr");
    RenderOptions options;
    options.environment = &map;
    options.capture = true;
    options.ssr = passes::SsrSettings{};
    const RenderResult r = renderScene(context(), scene::makeTempleScene(), options);
    std::size_t confident = 0;
    float worst = 0.0f;
    for (uint32_t y = 0; y < options.height; ++y)
        for (uint32_t x = 0; x < options.width; ++x) {
            const uint16_t* reflection = r.ssrReflection.texel<uint16_t>(x, y);
            const float confidence = glm::unpackHalf1x16(reflection[3]);
            if (confidence <= 0.0f)
                continue;
            ++confident;
            const glm::vec3 expected =
                texel(r.sceneColor, x, y) +
                confidence * texel(r.specular, x, y) * (texel(r.ssrReflection, x, y) - radiance);
            worst = std::max(worst, maxDifference(texel(r.ssrColor, x, y), expected));
        }
    std::printf("composite vs scene + c W (reflection - L): worst %.4f over %zu confident pixels\n", worst,
                confident);
    EXPECT_GT(confident, 1000u);
    EXPECT_LE(worst, 0.01f);
}

TEST_F(EnvironmentTest, SsrMissesReflectTheMap) {
    // The trace's own miss colour (what the reflection debug view shows where nothing was
    // hit) is the map's pre-filtered specular, as the composite's fallback: under a
    // constant map L every missed ray reads L, not the procedural sky.
    const glm::vec3 radiance(0.2f, 1.5f, 0.4f);
    const passes::EnvironmentMap map(context(), constantMap(64, 32, radiance), "green.hdr");
    RenderOptions options;
    options.environment = &map;
    options.capture = true;
    options.ssr = passes::SsrSettings{};
    const RenderResult r = renderScene(context(), scene::makeTempleScene(), options);
    std::size_t missed = 0;
    float worst = 0.0f;
    for (uint32_t y = 0; y < options.height; ++y)
        for (uint32_t x = 0; x < options.width; ++x) {
            if (r.hits.texel<float>(x, y)[2] != float(passes::SsrStatus::Miss))
                continue;
            ++missed;
            worst = std::max(worst, maxDifference(texel(r.ssrReflection, x, y), radiance));
        }
    std::printf("miss colour vs the map's L: worst %.4f over %zu missed pixels\n", worst, missed);
    EXPECT_GT(missed, 1000u);
    EXPECT_LE(worst, 0.01f);
}

} // namespace
} // namespace glint::testing
