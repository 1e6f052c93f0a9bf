// The ray-traced reference with an HDR environment map (glint-reference --environment):
// its CPU bake (tools/reference/environment_lighting) against the device's
// (passes/common/environment_map), and the reference against glint's composite when both
// are lit by the same map. The map is made here: a sky gradient, a coloured horizon band
// and a small bright sun, so every mip and lobe width sees structure.
#include "common/environment_map.h"
#include "environment_lighting.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "reference_comparison.h"
#include "reference_output.h"
#include "scene/builtin_scenes.h"

#include <cmath>
#include <cstdio>
#include <glm/gtc/packing.hpp>

using namespace glint;
using glint::testing::ComparisonGroup;
using glint::testing::GpuTest;

namespace {

io::HdrImage structuredSky(uint32_t width, uint32_t height) {
    io::HdrImage image{width, height, std::vector<float>(std::size_t(width) * height * 3)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const glm::vec3 d =
                reference::equirectDirection((glm::vec2(x, y) + 0.5f) / glm::vec2(width, height));
            glm::vec3 c = d.y > 0.0f
                              ? glm::mix(glm::vec3(0.8f, 0.7f, 0.6f), glm::vec3(0.2f, 0.35f, 0.9f), d.y)
                              : glm::vec3(0.15f, 0.12f, 0.1f);
            if (std::abs(d.y) < 0.1f)
                c *= glm::vec3(1.5f, 0.8f, 0.6f) * (1.0f + 0.5f * std::sin(8.0f * std::atan2(d.x, d.z)));
            if (glm::dot(d, glm::normalize(glm::vec3(0.4f, 0.6f, 0.7f))) > 0.995f)
                c = glm::vec3(40.0f, 36.0f, 30.0f);
            std::copy(&c.r, &c.r + 3, image.at(x, y));
        }
    return image;
}

glm::vec3 deviceTexel(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    const uint16_t* t = image.texel<uint16_t>(x, y);
    return {glm::unpackHalf1x16(t[0]), glm::unpackHalf1x16(t[1]), glm::unpackHalf1x16(t[2])};
}

gpu::HostImage readBaked(gpu::Context& context, const gpu::Image& image, uint32_t mip) {
    return gpu::readImage(context, image, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, mip);
}

// Mean and largest per-channel difference, relative to the device value (+ 0.01 absolute).
struct MapAgreement {
    double mean = 0.0, max = 0.0;
};

MapAgreement agreement(const gpu::HostImage& device, const reference::EnvironmentImage& cpu) {
    MapAgreement a;
    EXPECT_EQ(device.width, cpu.width);
    EXPECT_EQ(device.height, cpu.height);
    if (device.width != cpu.width || device.height != cpu.height)
        return {1e9, 1e9};
    for (uint32_t y = 0; y < cpu.height; ++y)
        for (uint32_t x = 0; x < cpu.width; ++x) {
            const glm::vec3 g = deviceTexel(device, x, y), c = cpu.at(int(x), int(y));
            const glm::vec3 e = glm::abs(g - c) / (g + 0.01f);
            const double m = std::max({e.x, e.y, e.z});
            a.mean += m;
            a.max = std::max(a.max, m);
        }
    a.mean /= double(cpu.width) * cpu.height;
    return a;
}

} // namespace

TEST(ReferenceEnvironment, BakeSizesAreTheDevicePasses) {
    EXPECT_EQ(reference::kSpecularLevels, passes::kEnvironmentSpecularLevels);
    EXPECT_EQ(reference::kSpecularMaxWidth, passes::kEnvironmentSpecularMaxWidth);
    EXPECT_EQ(reference::kSpecularMinWidth, passes::kEnvironmentSpecularMinWidth);
    EXPECT_EQ(reference::kIrradianceWidth, passes::kEnvironmentIrradianceWidth);
    EXPECT_EQ(reference::kSpecularSamples, passes::kEnvironmentSpecularSamples);
    EXPECT_EQ(reference::kIrradianceSamples, passes::kEnvironmentIrradianceSamples);
}

TEST_F(GpuTest, ReferenceEnvironmentBakeAgreesWithTheDevice) {
    const io::HdrImage sky = structuredSky(256, 128);
    const passes::EnvironmentMap device(context(), sky, "structured.hdr");
    const reference::EnvironmentLighting cpu(sky, "structured.hdr");
    ASSERT_EQ(cpu.radianceMips().size(), device.radiance().desc().mipLevels);
    for (uint32_t mip = 0; mip < cpu.radianceMips().size(); ++mip) {
        const MapAgreement a =
            agreement(readBaked(context(), device.radiance(), mip), cpu.radianceMips()[mip]);
        EXPECT_LT(a.max, 5e-3) << "radiance mip " << mip; // float16 rounding of the averages
    }
    for (uint32_t mip = 0; mip < cpu.specularMips().size(); ++mip) {
        const MapAgreement a =
            agreement(readBaked(context(), device.specular(), mip), cpu.specularMips()[mip]);
        std::printf("[ reference ] environment specular mip %u: mean relative difference %.5f, max %.4f\n",
                    mip, a.mean, a.max);
        EXPECT_LT(a.mean, 0.005) << "specular mip " << mip;
        // Measured on lavapipe: mean 0.0005-0.0021, max 0.0028, except mip 0 (roughness 0
        // reads the radiance): 0.2 at a texel on the sun's sharp edge, where the device's
        // sub-texel filter weights (8 bits on lavapipe) differ from exact bilinear ones.
        EXPECT_LT(a.max, mip == 0 ? 0.3 : 0.01) << "specular mip " << mip;
    }
    const MapAgreement a = agreement(readBaked(context(), device.irradiance(), 0), cpu.irradianceMap());
    std::printf("[ reference ] environment irradiance: mean relative difference %.5f, max %.4f\n", a.mean,
                a.max);
    EXPECT_LT(a.mean, 0.005);
    EXPECT_LT(a.max, 0.01);
}

// Mirror floor and sphere under the map: where the reflected ray leaves the scene (sky)
// SSR's fallback is the map's pre-filtered term and the reference's the map's radiance,
// so they agree closely; the reference without the map (the procedural sky) does not.
TEST_F(GpuTest, ReferenceEnvironmentMatchesTheComposite) {
    const io::HdrImage sky = structuredSky(256, 128);
    const passes::EnvironmentMap device(context(), sky, "structured.hdr");
    const reference::EnvironmentLighting cpu(sky, "structured.hdr");
    const scene::Scene s = reference::withReflectiveRoughness(scene::makeTempleScene(), 0.0f);
    passes::SsrSettings settings;
    settings.tracer = passes::SsrTracer::HiZ;
    glint::testing::RenderOptions options = glint::testing::referenceCaptureOptions(320, 180, settings);
    options.environment = &device;
    const glint::testing::RenderResult r = glint::testing::renderScene(context(), s, options);
    const auto withMap =
        glint::testing::traceReference(s, 320, 180, reference::ReflectionModel::Mirror, 1, &cpu);
    const auto withoutMap = glint::testing::traceReference(s, 320, 180, reference::ReflectionModel::Mirror);
    const auto c = glint::testing::compareWithReference(r, withMap, &cpu);
    const auto wrong = glint::testing::compareWithReference(r, withoutMap, &cpu);
    for (ComparisonGroup g : {ComparisonGroup::Visible, ComparisonGroup::Sky, ComparisonGroup::CannotKnow})
        std::printf(
            "[ reference ] environment map, %s: %zu pixels, mean error %.2f, FLIP %.4f (procedural-sky "
            "reference: %.2f, %.4f)\n",
            glint::testing::groupName(g), c[g].pixels, c[g].meanError, c[g].flipMean, wrong[g].meanError,
            wrong[g].flipMean);
    EXPECT_GT(c[ComparisonGroup::Sky].pixels, 5000u);
    EXPECT_LT(c[ComparisonGroup::Sky].meanError, 3.0);
    EXPECT_GT(wrong[ComparisonGroup::Sky].meanError, 3.0 * c[ComparisonGroup::Sky].meanError);
    EXPECT_LT(c[ComparisonGroup::Visible].flipMean, wrong[ComparisonGroup::Visible].flipMean);
}
