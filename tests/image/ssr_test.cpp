// SSR on lavapipe: agreement with the CPU reference (the article's tracer), identical loop
// versions, deferred vs forward, only pixels with a confident hit change, goldens, debug
// views and statistics against the hit buffer. Each image check is also run on what a
// tracer that never hits (the SSR-off image: every ray falls back to the environment)
// and the article's full-strength add would produce, and must fail there.
#include "golden_image.h"
#include "gpu_test.h"
#include "io/image_convert.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_ground_truth.h"
#include "ssr_reference.h"

#include <cstring>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::Pipeline;
using glint::testing::RenderOptions;
using glint::testing::RenderResult;
using passes::SsrTracer;

namespace {

RenderOptions withSsr(Pipeline pipeline, SsrTracer tracer, bool capture = false,
                      passes::SsrSettings s = passes::SsrSettings{}) {
    RenderOptions o;
    o.pipeline = pipeline;
    s.tracer = tracer;
    o.ssr = s;
    o.capture = capture;
    return o;
}

std::size_t differingTexels(const gpu::HostImage& a, const gpu::HostImage& b) {
    if (a.bytes.size() != b.bytes.size())
        return SIZE_MAX;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += a.bytesPerTexel)
        n += std::memcmp(&a.bytes[i], &b.bytes[i], a.bytesPerTexel) != 0;
    return n;
}

bool texelsEqual(const gpu::HostImage& a, const gpu::HostImage& b, uint32_t x, uint32_t y) {
    return std::memcmp(a.texel<uint8_t>(x, y), b.texel<uint8_t>(x, y), a.bytesPerTexel) == 0;
}

float alphaAt(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return v[3];
}

bool isHit(const gpu::HostImage& hits, uint32_t x, uint32_t y) {
    return hits.texel<float>(x, y)[2] == float(passes::SsrStatus::Hit);
}

// SSR must leave a pixel bit for bit as it was unless a hit with confidence landed
// there, and must visibly change the pixels where a confident hit meets a noticeable
// specular weight. `composited` is SSR's HDR output; `before` the scene colour.
std::vector<std::string> onlyConfidentHitsChange(const RenderResult& r, const gpu::HostImage& composited,
                                                 const gpu::HostImage& before) {
    std::size_t changedElsewhere = 0, confident = 0, changedConfident = 0;
    for (uint32_t y = 0; y < r.hits.height; ++y)
        for (uint32_t x = 0; x < r.hits.width; ++x) {
            const bool same = texelsEqual(composited, before, x, y);
            float w[4];
            io::texelAsFloat4(r.specular, x, y, w);
            const float confidence = alphaAt(r.ssrReflection, x, y);
            if (!isHit(r.hits, x, y) || confidence == 0.0f) {
                changedElsewhere += !same;
            } else if (confidence > 0.5f && w[0] + w[1] + w[2] > 0.1f) {
                ++confident;
                changedConfident += !same;
            }
        }
    std::vector<std::string> failures;
    if (changedElsewhere)
        failures.push_back(std::to_string(changedElsewhere) + " pixels without a confident hit changed");
    if (confident < 2000 || changedConfident < confident * 9 / 10)
        failures.push_back(std::to_string(changedConfident) + " of " + std::to_string(confident) +
                           " pixels with a confident hit changed");
    return failures;
}

} // namespace

TEST_F(GpuTest, SsrAgreesWithCpuReference) {
    for (Pipeline pipeline : {Pipeline::Deferred, Pipeline::Forward}) {
        SCOPED_TRACE(pipeline == Pipeline::Deferred ? "deferred" : "forward");
        // The CPU reference is of the article's tracer, so it runs with the article's settings.
        const auto options = withSsr(pipeline, SsrTracer::LinearV2, true, passes::SsrSettings::article());
        const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        const auto reference =
            glint::testing::traceReference(r.depth, r.normalMask, r.uniforms, *options.ssr);
        const auto c = glint::testing::compareHits(reference, r.hits, 1.0f);
        EXPECT_GT(c.reflective, 10000u) << "the floor and sphere must be traced";
        EXPECT_GE(c.agreement(), 0.995)
            << c.agreeing << " of " << c.reflective << " reflective pixels agree; " << c.statusMismatch
            << " differ in hit/miss, " << c.positionMismatch << " in hit position by more than a pixel";
        std::printf(
            "[ reference ] %s: %zu of %zu reflective pixels agree (%.3f %%), %zu hit/miss and %zu position "
            "mismatches\n",
            pipeline == Pipeline::Deferred ? "deferred" : "forward", c.agreeing, c.reflective,
            c.agreement() * 100.0, c.statusMismatch, c.positionMismatch);
    }
}

TEST_F(GpuTest, SsrLoopVersionsGiveIdenticalImages) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto v0 = glint::testing::renderScene(context(), temple,
                                                withSsr(Pipeline::Deferred, SsrTracer::LinearV0, true));
    for (SsrTracer tracer : {SsrTracer::LinearV1, SsrTracer::LinearV2}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const auto other =
            glint::testing::renderScene(context(), temple, withSsr(Pipeline::Deferred, tracer, true));
        EXPECT_EQ(differingTexels(v0.ssrColor, other.ssrColor), 0u) << "HDR SSR output differs";
        EXPECT_EQ(v0.image.pixels, other.image.pixels) << "final image differs";
        // Same hits; only the sample counts differ (batches of four).
        std::size_t hitsDiffer = 0;
        for (uint32_t y = 0; y < v0.hits.height; ++y)
            for (uint32_t x = 0; x < v0.hits.width; ++x)
                hitsDiffer += std::memcmp(v0.hits.texel<float>(x, y), other.hits.texel<float>(x, y), 12) != 0;
        EXPECT_EQ(hitsDiffer, 0u);
        EXPECT_EQ(v0.statistics.hitPixels, other.statistics.hitPixels);
        EXPECT_GE(other.statistics.totalSamples(), v0.statistics.totalSamples());
    }
}

TEST_F(GpuTest, SsrChangesOnlyPixelsWithAConfidentHit) {
    const scene::Scene temple = scene::makeTempleScene();
    for (SsrTracer tracer : {SsrTracer::LinearV2, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const auto r =
            glint::testing::renderScene(context(), temple, withSsr(Pipeline::Deferred, tracer, true));
        const auto failures = onlyConfidentHitsChange(r, r.ssrColor, r.sceneColor);
        EXPECT_TRUE(failures.empty()) << failures.front();
        // A tracer that never hits leaves the scene colour as it is; the article's add
        // changes every traced pixel, hit or not.
        EXPECT_FALSE(onlyConfidentHitsChange(r, r.sceneColor, r.sceneColor).empty());
        auto added = withSsr(Pipeline::Deferred, tracer, true);
        added.ssr->composite = passes::SsrComposite::ArticleAdd;
        const auto a = glint::testing::renderScene(context(), temple, added);
        EXPECT_FALSE(onlyConfidentHitsChange(r, a.ssrColor, r.sceneColor).empty());
    }
}

// The composite replaces the environment's specular term: where the reflection is the
// environment itself (a miss seen with full confidence would be), nothing may change, so
// the result never exceeds scene + W * reflection and never goes below scene - W * env.
TEST_F(GpuTest, SsrCompositeStaysWithinTheSpecularTerm) {
    const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(),
                                               withSsr(Pipeline::Deferred, SsrTracer::LinearV2, true));
    std::size_t above = 0, checked = 0;
    for (uint32_t y = 0; y < r.hits.height; ++y)
        for (uint32_t x = 0; x < r.hits.width; ++x) {
            float scene[4], out[4], refl[4], w[4];
            io::texelAsFloat4(r.sceneColor, x, y, scene);
            io::texelAsFloat4(r.ssrColor, x, y, out);
            io::texelAsFloat4(r.ssrReflection, x, y, refl);
            io::texelAsFloat4(r.specular, x, y, w);
            if (refl[3] <= 0.0f)
                continue;
            ++checked;
            for (int c = 0; c < 3; ++c)
                above += out[c] > scene[c] + refl[3] * w[c] * refl[c] + 2e-3f * (1.0f + scene[c]);
        }
    EXPECT_GT(checked, 2000u);
    EXPECT_EQ(above, 0u) << "the composite added more than the BRDF-weighted reflection";
}

TEST_F(GpuTest, SsrDeferredAndForwardAgree) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto deferred =
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Deferred, SsrTracer::LinearV2));
    const auto forward =
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Forward, SsrTracer::LinearV2));
    glint::testing::expectImagesAgree("ssr_deferred_vs_forward", deferred.image, forward.image);
    // A forward SSR that never hit (SSR off) or added at full strength would not agree.
    RenderOptions off;
    off.pipeline = Pipeline::Forward;
    auto added = withSsr(Pipeline::Forward, SsrTracer::LinearV2);
    added.ssr->composite = passes::SsrComposite::ArticleAdd;
    for (const RenderOptions& sabotaged : {off, added})
        EXPECT_FALSE(io::compareImages(glint::testing::renderScene(context(), temple, sabotaged).image,
                                       deferred.image, {})
                         .matches({}));
}

TEST_F(GpuTest, SsrMatchesGoldens) {
    const scene::Scene temple = scene::makeTempleScene();
    for (Pipeline pipeline : {Pipeline::Deferred, Pipeline::Forward}) {
        const std::string name =
            pipeline == Pipeline::Deferred ? "temple_ssr_deferred" : "temple_ssr_forward";
        SCOPED_TRACE(name);
        const auto image =
            glint::testing::renderScene(context(), temple, withSsr(pipeline, SsrTracer::LinearV2)).image;
        glint::testing::expectImageMatchesGolden(name, image);
        const auto golden = io::readPng(std::string(GLINT_GOLDEN_DIR) + "/" + name + ".png");
        RenderOptions off;
        off.pipeline = pipeline;
        auto added = withSsr(pipeline, SsrTracer::LinearV2);
        added.ssr->composite = passes::SsrComposite::ArticleAdd;
        for (const RenderOptions& sabotaged : {off, added})
            EXPECT_FALSE(
                io::compareImages(glint::testing::renderScene(context(), temple, sabotaged).image, golden, {})
                    .matches({}))
                << "the golden must tell SSR from no reflections and from the article's add";
    }
}

TEST_F(GpuTest, SsrDebugViewsShowTheHitBuffer) {
    const scene::Scene temple = scene::makeTempleScene();
    for (passes::SsrView view :
         {passes::SsrView::Reflection, passes::SsrView::HitMask, passes::SsrView::Steps}) {
        SCOPED_TRACE(passes::viewName(view));
        auto options = withSsr(Pipeline::Deferred, SsrTracer::LinearV2, true);
        options.ssr->view = view;
        const auto r = glint::testing::renderScene(context(), temple, options);
        glint::testing::expectImageMatchesGolden(std::string("temple_ssr_view_") + passes::viewName(view),
                                                 r.image);
        std::size_t wrong = 0, hits = 0;
        const uint32_t legend = std::max(r.image.height / 40, 4u);
        for (uint32_t y = 0; y < r.image.height; ++y)
            for (uint32_t x = 0; x < r.image.width; ++x) {
                const uint8_t* p = r.image.at(x, y);
                const float* h = r.hits.texel<float>(x, y);
                const auto status = passes::SsrStatus(int(h[2]));
                hits += status == passes::SsrStatus::Hit;
                if (view == passes::SsrView::HitMask) {
                    const bool green = p[1] > 150 && p[0]<100, red = p[0]> 150 &&
                                       p[1]<100, blue = p[2]> 150 && p[0] < 100 && p[1] < 150;
                    wrong += (status == passes::SsrStatus::Hit) != green ||
                             (status == passes::SsrStatus::Miss) != red ||
                             (status == passes::SsrStatus::NotTraced) != blue;
                } else if (view == passes::SsrView::Steps) {
                    // Traced pixels: the ramp's brightness grows with the sample count.
                    if (y < r.image.height - legend && status >= passes::SsrStatus::Miss && h[3] == 0.0f)
                        wrong += p[0] + p[1] + p[2] > 10;
                } else {
                    float v[4];
                    io::texelAsFloat4(r.ssrReflection, x, y, v);
                    const glm::vec3 expected = glint::testing::displayValue(glm::vec3(v[0], v[1], v[2]));
                    wrong += std::abs(p[0] - expected.r) > 3.0f || std::abs(p[1] - expected.g) > 3.0f ||
                             std::abs(p[2] - expected.b) > 3.0f;
                }
            }
        EXPECT_GT(hits, 2000u);
        EXPECT_EQ(wrong, 0u) << "pixels that do not show what the hit buffer / reflection image holds";
        if (view == passes::SsrView::Steps) {
            EXPECT_GT(r.statistics.maxSamples, 0u);
            const uint8_t* legendLeft = r.image.at(0, r.image.height - 1);
            const uint8_t* legendRight = r.image.at(r.image.width - 1, r.image.height - 1);
            EXPECT_LT(legendLeft[0] + legendLeft[1] + legendLeft[2], 30) << "ramp starts black";
            EXPECT_GT(legendRight[0] + legendRight[1] + legendRight[2], 600) << "ramp ends white";
        }
    }
}

TEST_F(GpuTest, SsrStatisticsMatchTheHitBuffer) {
    for (SsrTracer tracer : {SsrTracer::LinearV0, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(),
                                                   withSsr(Pipeline::Deferred, tracer, true));
        uint64_t samples = 0;
        uint32_t hits = 0, traced = 0, maxSamples = 0;
        for (uint32_t y = 0; y < r.hits.height; ++y)
            for (uint32_t x = 0; x < r.hits.width; ++x) {
                const float* h = r.hits.texel<float>(x, y);
                samples += uint64_t(h[3]);
                maxSamples = std::max(maxSamples, uint32_t(h[3]));
                hits += h[2] == 3.0f;
                traced += h[2] >= 2.0f;
            }
        EXPECT_EQ(r.statistics.totalSamples(), samples);
        EXPECT_EQ(r.statistics.hitPixels, hits);
        EXPECT_EQ(r.statistics.tracedPixels, traced);
        EXPECT_EQ(r.statistics.maxSamples, maxSamples);
        EXPECT_GT(hits, 0u);
    }
}

TEST(SsrSettings, InvalidSettingsAreRejectedWithTheirName) {
    passes::SsrSettings s;
    s.maxIterations = 0;
    EXPECT_THROW(passes::validateSettings(s), std::exception);
    auto expectRejected = [](const passes::SsrSettings& bad, const std::string& name) {
        try {
            passes::validateSettings(bad);
            ADD_FAILURE() << name << " accepted";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("SSR pass: " + name), std::string::npos) << e.what();
        }
    };
    s = {};
    s.maxThickness = -1.0f;
    expectRejected(s, "maxThickness");
    s = {};
    s.minAdvance = -1.0f;
    expectRejected(s, "minAdvance");
    s = {};
    s.maxRoughness = 1.5f;
    expectRejected(s, "maxRoughness");
    s = {};
    s.distanceFade = 2.0f;
    expectRejected(s, "distanceFade");
    s = {};
    s.maxDistance = 0.0f;
    expectRejected(s, "maxDistance");
    s = {};
    s.towardCameraFade = -0.5f;
    expectRejected(s, "towardCameraFade");
    s = {};
    s.linearBatch = 3;
    expectRejected(s, "linearBatch");
    s = {};
    s.minTraceOccupancy = 129;
    expectRejected(s, "minTraceOccupancy");
    EXPECT_NO_THROW(passes::validateSettings(passes::SsrSettings{}));
    EXPECT_NO_THROW(passes::validateSettings(passes::SsrSettings::article()));
    EXPECT_EQ(passes::parseTracer("linear-v1"), SsrTracer::LinearV1);
    EXPECT_FALSE(passes::parseTracer("linear-v3").has_value());
}
