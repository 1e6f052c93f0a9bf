// FLIP (engine/io/flip.h): the behaviours the paper describes, at small sizes.
#include "core/error.h"
#include "io/flip.h"

#include <gtest/gtest.h>
#include <random>

using glint::io::computeFlip;
using glint::io::FloatImage;

namespace {

FloatImage uniform(uint32_t w, uint32_t h, float value) {
    FloatImage image(w, h);
    for (glm::vec3& p : image.pixels)
        p = glm::vec3(value);
    return image;
}

FloatImage noise(uint32_t w, uint32_t h, unsigned seed) {
    FloatImage image(w, h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(0.0f, 1.0f);
    for (glm::vec3& p : image.pixels)
        p = {d(rng), d(rng), d(rng)};
    return image;
}

// A 1-pixel checkerboard of lo/hi; `phase` 1 is the same pattern shifted by one pixel.
FloatImage checkerboard(uint32_t w, uint32_t h, float lo, float hi, uint32_t phase) {
    FloatImage image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            image.at(x, y) = glm::vec3((x + y + phase) % 2 ? hi : lo);
    return image;
}

// Dark left part, bright right part, the edge at column `edge`.
FloatImage step(uint32_t w, uint32_t h, uint32_t edge) {
    FloatImage image(w, h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            image.at(x, y) = glm::vec3(x < edge ? 0.1f : 0.9f);
    return image;
}

} // namespace

TEST(Flip, PixelsPerDegreeOfThePapersViewingSetup) {
    // 0.7 m from a 0.7 m wide 3840-pixel monitor: 67.02 pixels per degree.
    EXPECT_NEAR(glint::io::kFlipDefaultPixelsPerDegree, 67.02, 0.01);
}

TEST(Flip, IdenticalImagesGiveZeroEverywhere) {
    const FloatImage a = noise(48, 32, 1);
    const auto map = computeFlip(a, a);
    ASSERT_EQ(map.error.size(), a.pixels.size());
    for (float e : map.error)
        ASSERT_EQ(e, 0.0f);
    EXPECT_EQ(map.mean(), 0.0);
}

TEST(Flip, IsSymmetricAndWithinZeroToOne) {
    const FloatImage a = noise(40, 24, 2), b = noise(40, 24, 3);
    const auto ab = computeFlip(a, b), ba = computeFlip(b, a);
    for (std::size_t i = 0; i < ab.error.size(); ++i) {
        ASSERT_GE(ab.error[i], 0.0f);
        ASSERT_LE(ab.error[i], 1.0f);
        ASSERT_NEAR(ab.error[i], ba.error[i], 1e-6f);
    }
    EXPECT_GT(ab.mean(), 0.05);
}

TEST(Flip, BlackAgainstWhiteIsNearlyTheLargestError) {
    // HyAB(black, white)^0.7 = 25.1 lies above 0.4 cmax (cmax = green vs blue, 41.3), in
    // the compressed top range [0.95, 1]: 0.95 + (25.1 - 16.5) / (41.3 - 16.5) x 0.05 = 0.967.
    const auto map = computeFlip(uniform(32, 32, 0.0f), uniform(32, 32, 1.0f));
    EXPECT_NEAR(map.mean(), 0.967, 0.005);
}

TEST(Flip, GrowsWithTheColourDifference) {
    const FloatImage reference = uniform(32, 32, 0.5f);
    double previous = 0.0;
    for (float d : {0.01f, 0.03f, 0.1f, 0.3f}) {
        const double e = computeFlip(reference, uniform(32, 32, 0.5f + d)).mean();
        EXPECT_GT(e, previous) << "difference " << d;
        previous = e;
    }
}

TEST(Flip, ContrastSensitivityHidesPixelScaleDetailButNotAnEdgeShift) {
    // A 1-pixel checkerboard at 67 pixels per degree is beyond what the eye resolves:
    // shifting it by a pixel (every pixel changes by 0.4) is nearly invisible, while
    // moving a large edge by two pixels, which changes far fewer pixels, is plainly seen.
    const auto checker =
        computeFlip(checkerboard(48, 48, 0.3f, 0.7f, 0), checkerboard(48, 48, 0.3f, 0.7f, 1));
    const auto edge = computeFlip(step(48, 48, 24), step(48, 48, 26));
    float edgeMax = 0.0f;
    for (float e : edge.error)
        edgeMax = std::max(edgeMax, e);
    EXPECT_LT(checker.mean(), 0.05);
    EXPECT_GT(edgeMax, 0.5f);
    EXPECT_GT(edge.at(25, 24), 10.0f * float(checker.mean()));
    // Far from the edge the images agree: no error there.
    EXPECT_LT(edge.at(2, 24), 0.01f);
}

TEST(Flip, FeatureDetectionRaisesTheErrorOfAnAddedPoint) {
    // One dot on a flat background: the CSF blurs its colour difference away, but the
    // point detector sees it, so the error at the dot is far above the blurred colour's.
    FloatImage dot = uniform(33, 33, 0.2f);
    dot.at(16, 16) = glm::vec3(1.0f);
    const auto map = computeFlip(uniform(33, 33, 0.2f), dot);
    FloatImage faint = uniform(33, 33, 0.2f);
    for (glm::vec3& p : faint.pixels) // the dot's energy spread over the image: no feature
        p += glm::vec3(0.8f / float(33 * 33));
    EXPECT_GT(map.at(16, 16), 0.3f);
    EXPECT_GT(map.at(16, 16), 5.0f * float(computeFlip(uniform(33, 33, 0.2f), faint).mean()));
}

TEST(Flip, DifferentSizesAreAnError) {
    EXPECT_THROW(computeFlip(uniform(8, 8, 0.0f), uniform(8, 9, 0.0f)), glint::Error);
}
