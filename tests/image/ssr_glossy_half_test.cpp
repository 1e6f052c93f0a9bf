// Glossy SSR at half resolution (SsrSettings::halfResolution with glossy on, issue 11
// item 1): one GGX ray per 2x2 quad, upsampled, then the same temporal accumulation and
// denoise at full resolution. After accumulation of a static camera the reflection must
// be close to the many-frame average the full-resolution chain converges to, with the
// error stated next to the full-resolution chain's; one raw half-resolution frame is
// farther, so the comparison can fail.
#include "glossy_renderer.h"
#include "gpu_test.h"
#include "io/image_convert.h"
#include "scene/builtin_scenes.h"

#include <cmath>
#include <cstdio>

using namespace glint;
using glint::testing::GlossyFrame;
using glint::testing::GlossyRenderer;
using glint::testing::GpuTest;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 180, kFrames = 24;

glm::vec4 texel(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return {v[0], v[1], v[2], v[3]};
}

// The premultiplied reflection (rgb x confidence): what the composite depends on linearly.
glm::vec3 premultiplied(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    const glm::vec4 r = texel(image, x, y);
    return glm::vec3(r) * r.a;
}

GlossyFrame accumulate(gpu::Context& context, const scene::Scene& s, const passes::SsrSettings& settings,
                       uint32_t frames) {
    GlossyRenderer renderer(context, s, kWidth, kHeight);
    GlossyFrame f;
    for (uint32_t i = 0; i < frames; ++i)
        f = renderer.render(s.camera, i, settings);
    return f;
}

// The average of `frames` raw full-resolution frames (other sample indices), premultiplied:
// the many-sample truth both chains converge to.
std::vector<glm::vec3> rawAverage(gpu::Context& context, const scene::Scene& s, passes::SsrSettings settings,
                                  uint32_t frames) {
    settings.view = passes::SsrView::Raw;
    GlossyRenderer renderer(context, s, kWidth, kHeight);
    std::vector<glm::vec3> average(std::size_t(kWidth) * kHeight, glm::vec3(0.0f));
    for (uint32_t i = 0; i < frames; ++i) {
        const GlossyFrame f =
            renderer.render(s.camera, 1000 + i, settings, glint::testing::GlossyCapture::RawOnly);
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x)
                average[y * kWidth + x] += premultiplied(f.raw, x, y) / float(frames);
    }
    return average;
}

struct Difference {
    std::size_t pixels = 0, far = 0; // far: mean |error| over 0.1
    double mean = 0.0;
};

// Mean |error| per channel of the premultiplied reflection against the truth, over the
// glossy pixels (rougher than the mirror cut-off, traced) of `frame`.
Difference difference(const GlossyFrame& frame, const gpu::HostImage& image,
                      const std::vector<glm::vec3>& truth, const passes::SsrSettings& s) {
    Difference d;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const float smoothness = texel(frame.normalMask, x, y).w;
            const float roughness = 1.0f - smoothness;
            if (smoothness <= 0.0f || roughness <= s.glossy.mirrorRoughness || roughness > s.maxRoughness)
                continue;
            const glm::vec3 e = glm::abs(premultiplied(image, x, y) - truth[y * kWidth + x]);
            const double m = (e.r + e.g + e.b) / 3.0;
            d.mean += m;
            d.far += m > 0.1;
            ++d.pixels;
        }
    if (d.pixels)
        d.mean /= double(d.pixels);
    return d;
}

} // namespace

TEST_F(GpuTest, SsrGlossyHalfResolutionConvergesCloseToFullResolution) {
    constexpr uint32_t kTruthFrames = 64;
    const scene::Scene temple = scene::makeTempleScene();
    for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        passes::SsrSettings full;
        full.tracer = tracer;
        full.glossy.enabled = true;
        passes::SsrSettings half = full;
        half.halfResolution = true;
        const std::vector<glm::vec3> truth = rawAverage(context(), temple, full, kTruthFrames);
        const GlossyFrame fullFrame = accumulate(context(), temple, full, kFrames);
        const GlossyFrame halfFrame = accumulate(context(), temple, half, kFrames);
        const GlossyFrame halfFirst = accumulate(context(), temple, half, 1);
        const Difference fullChain = difference(fullFrame, fullFrame.reflection, truth, full);
        const Difference halfChain = difference(fullFrame, halfFrame.reflection, truth, full);
        const Difference halfRaw = difference(fullFrame, halfFirst.raw, truth, full);
        std::printf(
            "glossy half resolution (%s): %zu glossy pixels; mean |error| against a %u-frame raw "
            "full-resolution average after %u frames: %.4f half resolution, %.4f full resolution; one raw "
            "half-resolution frame %.4f; %.2f %% (half) and %.2f %% (full) of pixels off by more than 0.1\n",
            passes::tracerName(tracer), halfChain.pixels, kTruthFrames, kFrames, halfChain.mean,
            fullChain.mean, halfRaw.mean, 100.0 * double(halfChain.far) / double(halfChain.pixels),
            100.0 * double(fullChain.far) / double(fullChain.pixels));
        // Measured on lavapipe (both tracers): 0.0121-0.0122 half resolution, 0.0062-0.0064
        // full resolution, 0.0165 one raw half-resolution frame; 1.9-2.1 % of pixels over 0.1
        // (full: 0.4 %).
        // The half-resolution floor is the upsample's, not noise: each pixel blends the rays
        // of its own and three neighbouring quads, traced from fixed pixels (a bias of a
        // pixel or two where the reflection changes fast, at reflected edges); the
        // neighbourhood clamp on the upsampled raw image adds 0.001 (measured with it off).
        ASSERT_GT(halfChain.pixels, 10000u);
        EXPECT_LT(halfChain.mean, 0.015);
        EXPECT_LT(halfChain.mean, 0.85 * halfRaw.mean);
        EXPECT_LT(halfChain.mean, 2.5 * fullChain.mean);
        EXPECT_LT(double(halfChain.far), 0.03 * double(halfChain.pixels));
    }
}
