// Glossy SSR on the orbit path (--camera-path orbit, issue 11 item 4): how far the chain's
// reflection lags behind the truth at the current camera, with the history reprojected
// by the surface's motion only and also by the reflected hit's (SsrGlossy::
// hitReprojection). The truth is the average of 64 raw frames at the last camera; the
// error is on the premultiplied reflection over the glossy pixels.
#include "glossy_renderer.h"
#include "gpu_test.h"
#include "io/image_convert.h"
#include "scene/builtin_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace glint;
using glint::testing::GlossyFrame;
using glint::testing::GlossyRenderer;
using glint::testing::GpuTest;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 180;
constexpr uint32_t kSettle = 8, kMoving = 12, kTruthFrames = 64;
constexpr float kDegreesPerFrame = 1.0f; // twice the samples' orbit, so lag shows in few frames

glm::vec3 premultiplied(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return glm::vec3(v[0], v[1], v[2]) * v[3];
}

scene::Camera orbit(const scene::Camera& start, float degrees) {
    scene::Camera c = start;
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));
    c.position = start.target + glm::vec3(turn * glm::vec4(start.position - start.target, 0.0f));
    return c;
}

struct Lag {
    double mean = 0.0;
    std::size_t pixels = 0;
};

Lag lagOnOrbit(gpu::Context& context, const scene::Scene& s, const passes::SsrSettings& settings,
               const std::vector<glm::vec3>& truth) {
    GlossyRenderer renderer(context, s, kWidth, kHeight);
    GlossyFrame f;
    uint32_t frame = 0;
    for (; frame < kSettle; ++frame)
        f = renderer.render(s.camera, frame, settings, glint::testing::GlossyCapture::RawOnly);
    for (uint32_t i = 1; i <= kMoving; ++i, ++frame)
        f = renderer.render(orbit(s.camera, kDegreesPerFrame * float(i)), frame, settings,
                            i < kMoving ? glint::testing::GlossyCapture::RawOnly
                                        : glint::testing::GlossyCapture::Everything);
    Lag lag;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            float n[4];
            io::texelAsFloat4(f.normalMask, x, y, n);
            const float roughness = 1.0f - n[3];
            if (n[3] <= 0.0f || roughness <= settings.glossy.mirrorRoughness ||
                roughness > settings.maxRoughness)
                continue;
            const glm::vec3 e = glm::abs(premultiplied(f.reflection, x, y) - truth[y * kWidth + x]);
            lag.mean += (e.r + e.g + e.b) / 3.0;
            ++lag.pixels;
        }
    lag.mean /= double(std::max<std::size_t>(lag.pixels, 1));
    return lag;
}

} // namespace

TEST_F(GpuTest, SsrGlossyHitReprojectionOnTheOrbitPath) {
    const scene::Scene temple = scene::makeTempleScene();
    passes::SsrSettings surface;
    surface.glossy.enabled = true;
    surface.tracer = passes::SsrTracer::HiZ;
    passes::SsrSettings hit = surface;
    hit.glossy.hitReprojection = true;

    // The truth at the last camera of the path.
    passes::SsrSettings raw = surface;
    raw.view = passes::SsrView::Raw;
    scene::Scene last = temple;
    last.camera = orbit(temple.camera, kDegreesPerFrame * float(kMoving));
    GlossyRenderer truthRenderer(context(), last, kWidth, kHeight);
    std::vector<glm::vec3> truth(std::size_t(kWidth) * kHeight, glm::vec3(0.0f));
    for (uint32_t i = 0; i < kTruthFrames; ++i) {
        const GlossyFrame f =
            truthRenderer.render(last.camera, 1000 + i, raw, glint::testing::GlossyCapture::RawOnly);
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x)
                truth[y * kWidth + x] += premultiplied(f.raw, x, y) / float(kTruthFrames);
    }
    const Lag bySurface = lagOnOrbit(context(), temple, surface, truth);
    const Lag byHit = lagOnOrbit(context(), temple, hit, truth);
    std::printf("glossy orbit (%.1f deg/frame, %u frames after %u static): mean |error| against a %u-frame "
                "average at the last camera over %zu glossy pixels: %.4f surface reprojection, %.4f with hit "
                "reprojection\n",
                double(kDegreesPerFrame), kMoving, kSettle, kTruthFrames, bySurface.pixels, bySurface.mean,
                byHit.mean);
    // Measured on lavapipe: 0.0171 by the surface's motion, 0.0136 with hit reprojection
    // (a static camera's chain after 20 frames: about 0.006).
    ASSERT_GT(bySurface.pixels, 10000u);
    EXPECT_EQ(bySurface.pixels, byHit.pixels);
    EXPECT_LT(byHit.mean, 0.9 * bySurface.mean);
}

// Hit reprojection takes the hit buffer from the trace's hit-buffer variant (ssr_hits.comp),
// not the instrumented one: no statistics buffer, no atomics, and the same images bit for
// bit as with the instrumented trace (same hits, same history) over a few orbit frames.
TEST_F(GpuTest, SsrGlossyHitReprojectionNeedsNoInstrumentedTrace) {
    constexpr uint32_t kSmallWidth = 160, kSmallHeight = 90, kFrames = 4;
    const scene::Scene temple = scene::makeTempleScene();
    for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        passes::SsrSettings plain;
        plain.glossy.enabled = true;
        plain.glossy.hitReprojection = true;
        plain.tracer = tracer;
        passes::SsrSettings instrumented = plain;
        instrumented.instrument = true;
        ASSERT_TRUE(plain.writesHits());
        ASSERT_FALSE(plain.instrumented());
        GlossyRenderer a(context(), temple, kSmallWidth, kSmallHeight);
        GlossyRenderer b(context(), temple, kSmallWidth, kSmallHeight);
        for (uint32_t i = 0; i < kFrames; ++i) {
            const scene::Camera camera = orbit(temple.camera, kDegreesPerFrame * float(i));
            const GlossyFrame p = a.render(camera, i, plain);
            const GlossyFrame q = b.render(camera, i, instrumented);
            auto has = [](const GlossyFrame& f, const char* pass) {
                return std::find(f.passes.begin(), f.passes.end(), pass) != f.passes.end();
            };
            EXPECT_FALSE(has(p, "ssr-statistics-clear"));
            EXPECT_TRUE(has(q, "ssr-statistics-clear"));
            ASSERT_EQ(p.hits.bytes.size(), std::size_t(kSmallWidth) * kSmallHeight * 16);
            EXPECT_TRUE(p.hits.bytes == q.hits.bytes) << "frame " << i;
            EXPECT_TRUE(p.reflection.bytes == q.reflection.bytes) << "frame " << i;
            EXPECT_TRUE(p.historyInfo.bytes == q.historyInfo.bytes) << "frame " << i;
            EXPECT_TRUE(p.color.bytes == q.color.bytes) << "frame " << i;
            std::size_t hitPixels = 0;
            for (uint32_t y = 0; y < kSmallHeight; ++y)
                for (uint32_t x = 0; x < kSmallWidth; ++x)
                    hitPixels += p.hits.texel<float>(x, y)[2] == 3.0f ? 1 : 0;
            EXPECT_GT(hitPixels, std::size_t(kSmallWidth) * kSmallHeight / 20) << "frame " << i;
        }
    }
}
