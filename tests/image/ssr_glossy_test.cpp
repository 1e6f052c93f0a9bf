// Glossy SSR (issue 11): mirrors keep the exact ray bit for bit, a static camera converges
// to a many-sample average of the raw stochastic tracer, a moving camera rejects the
// history where it uncovers surfaces (no ghosts) and keeps it elsewhere, and a camera cut
// resets the history. Small frames (320x180) and few frames: CI runs this twice.
#include "glossy_renderer.h"
#include "gpu_test.h"
#include "io/image_convert.h"
#include "scene/builtin_scenes.h"
#include "ssr/ssr_camera.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

using namespace glint;
using glint::testing::GlossyFrame;
using glint::testing::GlossyRenderer;
using glint::testing::GpuTest;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 180;

passes::SsrSettings glossySettings() {
    passes::SsrSettings s;
    s.glossy.enabled = true;
    return s;
}

glm::vec4 texel(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return {v[0], v[1], v[2], v[3]};
}

// Pixels the glossy chain accumulates: traced, rougher than the mirror cut-off.
bool isGlossy(const gpu::HostImage& normalMask, uint32_t x, uint32_t y, const passes::SsrSettings& s) {
    const float smoothness = texel(normalMask, x, y).w;
    const float roughness = 1.0f - smoothness;
    return smoothness > 0.0f && roughness > s.glossy.mirrorRoughness && roughness <= s.maxRoughness;
}

// The premultiplied reflection (rgb * confidence, confidence): what the composite's
// result depends on linearly, so averages of it are comparable.
glm::vec4 premultiplied(glm::vec4 r) {
    return {glm::vec3(r) * r.a, r.a};
}

std::size_t differingTexels(const gpu::HostImage& a, const gpu::HostImage& b) {
    if (a.bytes.size() != b.bytes.size() || a.bytes.empty())
        return SIZE_MAX;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += a.bytesPerTexel)
        n += std::memcmp(&a.bytes[i], &b.bytes[i], a.bytesPerTexel) != 0;
    return n;
}

scene::Scene mirrorTemple() {
    scene::Scene s = scene::makeTempleScene();
    for (scene::Material& m : s.materials)
        if (m.name == "floor" || m.name == "sphere") {
            m.roughness = 0.0f;
            m.roughnessVariation = 0.0f;
        }
    return s;
}

// View distance (clip w) of the surface at a pixel of a frame, from its depth.
float viewDistanceAt(const GlossyFrame& f, int x, int y) {
    const float depth = texel(f.depth, uint32_t(x), uint32_t(y)).r;
    const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(kWidth, kHeight) * 2.0f - 1.0f;
    const glm::vec4 world = f.uniforms.inverseViewProjection * glm::vec4(ndc, depth, 1.0f);
    return (f.uniforms.viewProjection * (world / world.w)).w;
}

void checkGhosting(gpu::Context& context, const passes::SsrSettings& settings);

} // namespace

TEST(SsrGlossyCamera, JumpsAreCutsAndMotionIsNot) {
    const glm::mat4 a = glm::lookAt(glm::vec3(0, 2, 8), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    const glm::mat4 nearby = glm::lookAt(glm::vec3(0.1f, 2, 8), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    const glm::mat4 far = glm::lookAt(glm::vec3(5, 2, 8), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    const glm::mat4 turned = glm::lookAt(glm::vec3(0, 2, 8), glm::vec3(8, 1, 8), glm::vec3(0, 1, 0));
    EXPECT_FALSE(passes::cameraJumped(a, a, 2.0f, 30.0f));
    EXPECT_FALSE(passes::cameraJumped(a, nearby, 2.0f, 30.0f));
    EXPECT_TRUE(passes::cameraJumped(a, far, 2.0f, 30.0f));
    EXPECT_TRUE(passes::cameraJumped(a, turned, 2.0f, 30.0f));
}

TEST_F(GpuTest, SsrGlossySettingsAreChecked) {
    passes::SsrSettings s = glossySettings();
    s.glossy.maxHistory = 0;
    EXPECT_THROW(passes::validateSettings(s), Error);
    s = glossySettings();
    s.glossy.denoiseRadius = std::nanf("");
    EXPECT_THROW(passes::validateSettings(s), Error);
    s = passes::SsrSettings{};
    s.view = passes::SsrView::Denoised; // a glossy view without glossy rays
    EXPECT_THROW(passes::validateSettings(s), Error);
    EXPECT_NO_THROW(passes::validateSettings(glossySettings()));
}

// With every traced surface a mirror, glossy SSR (stochastic rays, temporal, denoise)
// must give SSR's mirror result bit for bit, also after several frames; on the real
// temple (rough floor and sphere) it must differ, so the comparison can fail.
TEST_F(GpuTest, SsrGlossyRoughnessZeroIsTheMirrorResultBitForBit) {
    const scene::Scene mirrors = mirrorTemple();
    for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
        passes::SsrSettings mirrorSettings;
        mirrorSettings.tracer = tracer;
        passes::SsrSettings glossy = glossySettings();
        glossy.tracer = tracer;
        GlossyRenderer mirrorRenderer(context(), mirrors, kWidth, kHeight);
        GlossyRenderer glossyRenderer(context(), mirrors, kWidth, kHeight);
        const GlossyFrame expected = mirrorRenderer.render(mirrors.camera, 0, mirrorSettings);
        GlossyFrame got;
        for (uint32_t frame = 0; frame < 3; ++frame)
            got = glossyRenderer.render(mirrors.camera, frame, glossy);
        EXPECT_EQ(differingTexels(expected.color, got.color), 0u) << passes::tracerName(tracer);
        EXPECT_EQ(differingTexels(expected.reflection, got.reflection), 0u) << passes::tracerName(tracer);
    }

    const scene::Scene temple = scene::makeTempleScene();
    GlossyRenderer mirrorTempleRenderer(context(), temple, kWidth, kHeight);
    GlossyRenderer glossyTempleRenderer(context(), temple, kWidth, kHeight);
    const std::size_t differ =
        differingTexels(mirrorTempleRenderer.render(temple.camera, 0, passes::SsrSettings{}).color,
                        glossyTempleRenderer.render(temple.camera, 0, glossySettings()).color);
    EXPECT_GT(differ, 2000u) << "glossy rays changed too few pixels of the rough temple";
}

// A static camera: after kFrames frames the denoised reflection approaches the average of
// 256 frames of the raw stochastic tracer (other sample indices; Hi-Z tracer), far closer
// than one raw frame does and nearly as close as a plain average of as many frames.
TEST_F(GpuTest, SsrGlossyStaticCameraConvergesToTheManySampleAverage) {
    constexpr uint32_t kFrames = 24, kReferenceSamples = 256;
    const scene::Scene temple = scene::makeTempleScene();
    passes::SsrSettings settings = glossySettings();
    settings.tracer = passes::SsrTracer::HiZ;
    passes::SsrSettings rawOnly = settings;
    rawOnly.view = passes::SsrView::Raw;
    GlossyRenderer reference(context(), temple, kWidth, kHeight);
    std::vector<glm::vec4> average(std::size_t(kWidth) * kHeight, glm::vec4(0.0f));
    std::vector<glm::vec4> plain(average.size(), glm::vec4(0.0f)); // the first kFrames samples, averaged
    GlossyFrame last;
    for (uint32_t i = 0; i < kReferenceSamples; ++i) {
        last = reference.render(temple.camera, 1000 + i, rawOnly, glint::testing::GlossyCapture::RawOnly);
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x) {
                const glm::vec4 sample = premultiplied(texel(last.raw, x, y));
                average[y * kWidth + x] += sample / float(kReferenceSamples);
                if (i < kFrames)
                    plain[y * kWidth + x] += sample / float(kFrames);
            }
    }
    GlossyRenderer chain(context(), temple, kWidth, kHeight);
    GlossyFrame frame;
    for (uint32_t i = 0; i < kFrames; ++i)
        frame = chain.render(temple.camera, i, settings);

    double denoisedError = 0.0, rawError = 0.0, plainError = 0.0;
    std::size_t pixels = 0, far = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            if (!isGlossy(frame.normalMask, x, y, settings))
                continue;
            const glm::vec4 truth = average[y * kWidth + x];
            const glm::vec4 d = premultiplied(texel(frame.reflection, x, y)) - truth;
            const glm::vec4 r = premultiplied(texel(frame.raw, x, y)) - truth;
            const double e = (std::abs(d.r) + std::abs(d.g) + std::abs(d.b)) / 3.0;
            denoisedError += e;
            rawError += (std::abs(r.r) + std::abs(r.g) + std::abs(r.b)) / 3.0;
            const glm::vec4 p = plain[y * kWidth + x] - truth;
            plainError += (std::abs(p.r) + std::abs(p.g) + std::abs(p.b)) / 3.0;
            far += e > 0.1;
            ++pixels;
        }
    ASSERT_GT(pixels, 10000u) << "the temple's floor and sphere should be glossy";
    denoisedError /= double(pixels);
    rawError /= double(pixels);
    plainError /= double(pixels);
    std::printf("glossy convergence: %zu glossy pixels; mean |error| vs the %u-sample average: %.4f after %u "
                "frames (denoised), %.4f for one raw frame, %.4f for a plain average of %u raw frames; %.2f "
                "%% of pixels "
                "off by more than 0.1\n",
                pixels, kReferenceSamples, denoisedError, kFrames, rawError, plainError, kFrames,
                100.0 * double(far) / double(pixels));
    // Measured on lavapipe: 0.0058, one raw frame 0.0186, a plain average of 24 frames
    // 0.0048 (the clamp and the near-mirror history cap cost a little convergence, the
    // price of not ghosting under motion).
    EXPECT_LT(denoisedError, 0.01);
    EXPECT_LT(denoisedError, rawError * 0.4);
    EXPECT_LT(denoisedError, plainError * 1.5);
    EXPECT_LT(double(far), 0.02 * double(pixels));
}

// A camera that slides sideways uncovers floor behind the columns and the sphere. Where
// the previous frame saw another surface the history must be rejected (a ghost would keep
// it); where it saw the same surface the history must survive (else nothing accumulates
// under motion). A cut (camera jump) resets everything.
// Also with the history reprojected by the reflected hit's motion (hitReprojection).
TEST_F(GpuTest, SsrGlossyMovingCameraRejectsDisoccludedHistory) {
    for (bool hitReprojection : {false, true}) {
        SCOPED_TRACE(hitReprojection ? "hit reprojection" : "surface reprojection");
        passes::SsrSettings settings = glossySettings();
        settings.glossy.hitReprojection = hitReprojection;
        checkGhosting(context(), settings);
    }
}

namespace {

void checkGhosting(gpu::Context& context, const passes::SsrSettings& settings) {
    const scene::Scene temple = scene::makeTempleScene();
    GlossyRenderer renderer(context, temple, kWidth, kHeight);
    scene::Camera camera = temple.camera;
    GlossyFrame previous;
    for (uint32_t i = 0; i < 8; ++i) // settle a history
        previous = renderer.render(camera, i, settings);
    std::size_t disoccluded = 0, disoccludedRejected = 0, stable = 0, stableRejected = 0;
    for (uint32_t i = 8; i < 14; ++i) {
        camera.position.x += 0.08f;
        camera.target.x += 0.08f;
        const GlossyFrame f = renderer.render(camera, i, settings);
        EXPECT_FALSE(f.historyReset);
        for (uint32_t y = 0; y < kHeight; ++y)
            for (uint32_t x = 0; x < kWidth; ++x) {
                if (!isGlossy(f.normalMask, x, y, settings))
                    continue;
                // Where this surface point was in the previous frame, and what it saw there.
                const float depth = texel(f.depth, x, y).r;
                const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(kWidth, kHeight) * 2.0f - 1.0f;
                glm::vec4 world = f.uniforms.inverseViewProjection * glm::vec4(ndc, depth, 1.0f);
                world /= world.w;
                const glm::vec4 clip = previous.uniforms.viewProjection * world;
                const glm::vec2 uv = glm::vec2(clip) / clip.w * 0.5f + 0.5f;
                const int px = int(std::floor(uv.x * kWidth)), py = int(std::floor(uv.y * kHeight));
                const bool rejected = texel(f.historyInfo, x, y).x < 1.5f;
                if (px < 1 || py < 1 || px >= int(kWidth) - 1 || py >= int(kHeight) - 1)
                    continue; // off screen before: rejected trivially, not what this measures
                // The nearest 2x2 texels must all have seen another surface (or all this one).
                int other = 0, same = 0;
                for (int dy = 0; dy <= 1; ++dy)
                    for (int dx = 0; dx <= 1; ++dx) {
                        const int qx = int(std::floor(uv.x * kWidth - 0.5f)) + dx;
                        const int qy = int(std::floor(uv.y * kHeight - 0.5f)) + dy;
                        const float seen = viewDistanceAt(previous, qx, qy);
                        const float relative = std::abs(seen - clip.w) / clip.w;
                        other += relative > 0.10f || !isGlossy(previous.normalMask, qx, qy, settings);
                        same += relative < 0.01f;
                    }
                if (other == 4) {
                    ++disoccluded;
                    disoccludedRejected += rejected;
                } else if (same == 4) {
                    ++stable;
                    stableRejected += rejected;
                }
            }
        previous = f;
    }
    const double rejectedWhereUncovered =
        double(disoccludedRejected) / double(std::max<std::size_t>(disoccluded, 1));
    const double rejectedWhereSame = double(stableRejected) / double(std::max<std::size_t>(stable, 1));
    std::printf(
        "glossy ghosting (%s): %zu uncovered pixel-frames, %.1f %% history rejected; %zu same-surface "
        "pixel-frames, %.1f %% rejected\n",
        settings.glossy.hitReprojection ? "hit reprojection" : "surface reprojection", disoccluded,
        100.0 * rejectedWhereUncovered, stable, 100.0 * rejectedWhereSame);
    EXPECT_GT(disoccluded, 100u) << "the camera path should uncover surfaces";
    EXPECT_GE(rejectedWhereUncovered, 0.98);
    EXPECT_LE(rejectedWhereSame, 0.10);

    // A cut: the history is reset, every glossy pixel starts over.
    camera.position += glm::vec3(6.0f, 0.0f, -3.0f);
    const GlossyFrame cut = renderer.render(camera, 20, settings);
    EXPECT_TRUE(cut.historyReset);
    std::size_t kept = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x)
            kept += isGlossy(cut.normalMask, x, y, settings) && texel(cut.historyInfo, x, y).x > 1.5f;
    EXPECT_EQ(kept, 0u);
}

} // namespace
