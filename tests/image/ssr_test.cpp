// SSR on lavapipe: agreement with the CPU reference, identical loop versions, deferred
// vs forward, only reflective pixels change, goldens, debug views and statistics.
#include "golden_image.h"
#include "gpu_test.h"
#include "io/image_convert.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_reference.h"

#include <cstring>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::Pipeline;
using glint::testing::RenderOptions;
using passes::SsrTracer;

namespace {

RenderOptions withSsr(Pipeline pipeline, SsrTracer tracer, bool capture = false) {
    RenderOptions o;
    o.pipeline = pipeline;
    passes::SsrSettings s;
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

} // namespace

TEST_F(GpuTest, SsrAgreesWithCpuReference) {
    for (Pipeline pipeline : {Pipeline::Deferred, Pipeline::Forward}) {
        SCOPED_TRACE(pipeline == Pipeline::Deferred ? "deferred" : "forward");
        const auto options = withSsr(pipeline, SsrTracer::LinearV2, true);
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

TEST_F(GpuTest, SsrChangesOnlyReflectivePixels) {
    const scene::Scene temple = scene::makeTempleScene();
    RenderOptions off;
    off.capture = true;
    const auto without = glint::testing::renderScene(context(), temple, off);
    const auto with = glint::testing::renderScene(context(), temple,
                                                  withSsr(Pipeline::Deferred, SsrTracer::LinearV2, true));
    std::size_t reflective = 0, changedElsewhere = 0, changedReflective = 0;
    for (uint32_t y = 0; y < with.normalMask.height; ++y)
        for (uint32_t x = 0; x < with.normalMask.width; ++x) {
            float nm[4];
            io::texelAsFloat4(with.normalMask, x, y, nm);
            const bool same =
                std::memcmp(with.ssrColor.texel<uint8_t>(x, y), without.sceneColor.texel<uint8_t>(x, y),
                            with.ssrColor.bytesPerTexel) == 0;
            const bool samePng = std::memcmp(with.image.at(x, y), without.image.at(x, y), 4) == 0;
            if (nm[3] == 0.0f) {
                changedElsewhere += !same || !samePng;
            } else {
                ++reflective;
                changedReflective += !same;
            }
        }
    EXPECT_EQ(changedElsewhere, 0u) << "non-reflective pixels must be bit-identical to SSR off";
    EXPECT_GT(changedReflective, reflective / 2) << "SSR must change the reflective pixels";
}

TEST_F(GpuTest, SsrDeferredAndForwardAgree) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto deferred =
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Deferred, SsrTracer::LinearV2));
    const auto forward =
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Forward, SsrTracer::LinearV2));
    glint::testing::expectImagesAgree("ssr_deferred_vs_forward", deferred.image, forward.image);
}

TEST_F(GpuTest, SsrMatchesGoldens) {
    const scene::Scene temple = scene::makeTempleScene();
    glint::testing::expectImageMatchesGolden(
        "temple_ssr_deferred",
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Deferred, SsrTracer::LinearV2))
            .image);
    glint::testing::expectImageMatchesGolden(
        "temple_ssr_forward",
        glint::testing::renderScene(context(), temple, withSsr(Pipeline::Forward, SsrTracer::LinearV2))
            .image);
}

TEST_F(GpuTest, SsrDebugViewsShowWhatTheyClaim) {
    const scene::Scene temple = scene::makeTempleScene();
    for (passes::SsrView view :
         {passes::SsrView::Reflection, passes::SsrView::HitMask, passes::SsrView::Steps}) {
        SCOPED_TRACE(passes::viewName(view));
        auto options = withSsr(Pipeline::Deferred, SsrTracer::LinearV2);
        options.ssr->view = view;
        const auto r = glint::testing::renderScene(context(), temple, options);
        glint::testing::expectImageMatchesGolden(std::string("temple_ssr_view_") + passes::viewName(view),
                                                 r.image);
        if (view == passes::SsrView::HitMask) {
            std::size_t green = 0, red = 0;
            for (uint32_t y = 0; y < r.image.height; ++y)
                for (uint32_t x = 0; x < r.image.width; ++x) {
                    const uint8_t* p = r.image.at(x, y);
                    green += p[1] > 150 && p[0] < 100;
                    red += p[0] > 150 && p[1] < 100;
                }
            EXPECT_GT(green, 2000u) << "hits (the temple and sphere in the floor)";
            EXPECT_GT(red, 500u) << "misses";
        }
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
    const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(),
                                               withSsr(Pipeline::Deferred, SsrTracer::LinearV0, true));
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

TEST(SsrSettings, InvalidSettingsAreRejectedWithTheirName) {
    passes::SsrSettings s;
    s.maxIterations = 0;
    EXPECT_THROW(passes::validateSettings(s), std::exception);
    s = {};
    s.maxThickness = -1.0f;
    try {
        passes::validateSettings(s);
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("SSR pass: maxThickness"), std::string::npos);
    }
    EXPECT_EQ(passes::parseTracer("linear-v1"), SsrTracer::LinearV1);
    EXPECT_FALSE(passes::parseTracer("linear-v3").has_value());
}
