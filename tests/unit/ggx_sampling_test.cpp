// The reference's GGX sampling (tools/reference/ggx_sampling.h): visible normals face
// the viewer's hemisphere, collapse onto the normal for a mirror, and the lobe keeps
// less energy (Smith masking) the rougher it is.
#include "ggx_sampling.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace glint::reference;

namespace {

// E[G1(l)] over visible-normal samples: the directional albedo of GGX with Fresnel 1.
double albedo(float roughness, float nDotV, uint32_t count = 2048) {
    const glm::vec3 n(0, 0, 1), v(std::sqrt(1.0f - nDotV * nDotV), 0.0f, nDotV);
    const float alpha = roughness * roughness;
    double sum = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::vec3 h = sampleVisibleNormal(n, v, alpha, hammersley(i, count, pixelRotation(3, 5)));
        sum += smithG1(glm::dot(n, glm::reflect(-v, h)), alpha);
    }
    return sum / count;
}

} // namespace

TEST(GgxSampling, VisibleNormalsAreUnitAndFaceTheViewer) {
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.8f, -0.2f));
    const glm::vec3 v = glm::normalize(glm::vec3(-0.5f, 0.4f, 0.6f));
    for (float roughness : {0.05f, 0.4f, 1.0f})
        for (uint32_t i = 0; i < 256; ++i) {
            const glm::vec3 h =
                sampleVisibleNormal(n, v, roughness * roughness, hammersley(i, 256, {0.1f, 0.2f}));
            ASSERT_NEAR(glm::length(h), 1.0f, 1e-4f);
            ASSERT_GT(glm::dot(h, n), 0.0f);
            ASSERT_GE(glm::dot(h, v), -1e-4f) << "a visible normal never faces away from the viewer";
        }
}

TEST(GgxSampling, AMirrorLobeIsTheNormal) {
    const glm::vec3 n(0, 1, 0), v = glm::normalize(glm::vec3(0.2f, 0.5f, 0.7f));
    for (uint32_t i = 0; i < 64; ++i)
        EXPECT_GT(glm::dot(sampleVisibleNormal(n, v, 1e-4f, hammersley(i, 64, {0.5f, 0.5f})), n), 0.9999f);
    EXPECT_NEAR(albedo(0.01f, 0.7f), 1.0, 1e-3);
}

TEST(GgxSampling, RougherLobesLoseMoreEnergy) {
    // GGX with Smith masking is not energy conserving: its directional albedo falls with
    // roughness (Kulla and Conty, "Revisiting Physically Based Shading at Imageworks", 2017),
    // and at moderate roughness also toward grazing views.
    EXPECT_GT(albedo(0.1f, 0.5f), 0.99);
    EXPECT_GT(albedo(0.3f, 0.5f), albedo(0.5f, 0.5f));
    EXPECT_GT(albedo(0.5f, 0.5f), albedo(0.8f, 0.5f));
    EXPECT_GT(albedo(0.5f, 0.9f), albedo(0.5f, 0.2f));
    EXPECT_LT(albedo(1.0f, 0.5f), 0.7);
}

TEST(GgxSampling, HammersleyPointsCoverTheSquareEvenly) {
    // Every quarter of the unit square gets a quarter of the points, whatever the rotation.
    uint32_t quadrants[4] = {};
    for (uint32_t i = 0; i < 1024; ++i) {
        const glm::vec2 p = hammersley(i, 1024, pixelRotation(7, 11));
        ASSERT_GE(p.x, 0.0f);
        ASSERT_LT(p.x, 1.0f);
        ASSERT_GE(p.y, 0.0f);
        ASSERT_LT(p.y, 1.0f);
        ++quadrants[(p.x >= 0.5f) + 2 * (p.y >= 0.5f)];
    }
    for (uint32_t q : quadrants)
        EXPECT_NEAR(double(q), 256.0, 2.0);
}
