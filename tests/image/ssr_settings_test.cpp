// SSR settings against the hit buffer: each fade's confidence follows its formula, the
// thickness modes differ as measured on the ground truth, rays toward the camera are
// traced or not, and the roughness cut-off decides what is traced.
#include "gpu_test.h"
#include "io/image_convert.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_ground_truth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::RenderOptions;
using glint::testing::RenderResult;
using passes::SsrStatus;

namespace {

// Default settings with every fade off; `change` turns on what a test looks at.
template <class F>
RenderResult renderWith(gpu::Context& context, F change, scene::Scene scene = scene::makeTempleScene()) {
    RenderOptions o;
    o.capture = true;
    passes::SsrSettings s;
    s.edgeFade = 0.0f;
    s.distanceFade = 0.0f;
    s.towardCameraFade = 0.0f;
    change(s);
    o.ssr = s;
    return glint::testing::renderScene(context, scene, o);
}

SsrStatus statusAt(const RenderResult& r, uint32_t x, uint32_t y) {
    return SsrStatus(int(r.hits.texel<float>(x, y)[2]));
}

float confidenceAt(const RenderResult& r, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(r.ssrReflection, x, y, v);
    return v[3];
}

glm::vec3 viewPosition(const RenderResult& r, glm::vec2 uv) {
    const uint32_t x = std::min(uint32_t(uv.x * float(r.depth.width)), r.depth.width - 1);
    const uint32_t y = std::min(uint32_t(uv.y * float(r.depth.height)), r.depth.height - 1);
    const glm::vec4 p =
        r.uniforms.inverseProjection * glm::vec4(uv * 2.0f - 1.0f, *r.depth.texel<float>(x, y), 1.0f);
    return glm::vec3(p) / p.w;
}

glm::vec3 reflectionDirection(const RenderResult& r, uint32_t x, uint32_t y) {
    float nm[4];
    io::texelAsFloat4(r.normalMask, x, y, nm);
    const glm::vec3 n =
        glm::vec3(r.uniforms.view * glm::vec4(glm::normalize(glm::vec3(nm[0], nm[1], nm[2])), 0.0f));
    const glm::vec2 uv = (glm::vec2(float(x), float(y)) + 0.5f) / glm::vec2(r.depth.width, r.depth.height);
    return glm::reflect(glm::normalize(viewPosition(r, uv)), n);
}

// Checks the confidence of every hit against `expected`; returns (hits, partly faded).
template <class F>
std::pair<std::size_t, std::size_t> expectConfidence(const RenderResult& r, F expected, float tolerance) {
    std::size_t hits = 0, faded = 0, wrong = 0;
    for (uint32_t y = 0; y < r.hits.height; ++y)
        for (uint32_t x = 0; x < r.hits.width; ++x) {
            const float c = confidenceAt(r, x, y);
            if (statusAt(r, x, y) != SsrStatus::Hit) {
                wrong += c != 0.0f;
                continue;
            }
            ++hits;
            const float e =
                expected(x, y, glm::vec2(r.hits.texel<float>(x, y)[0], r.hits.texel<float>(x, y)[1]));
            faded += e < 0.99f;
            wrong += std::abs(c - e) > tolerance;
        }
    EXPECT_EQ(wrong, 0u) << "confidence differs from the fade's formula (or a miss has confidence)";
    return {hits, faded};
}

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

} // namespace

TEST_F(GpuTest, SsrFadesOffGiveFullConfidence) {
    const auto r = renderWith(context(), [](passes::SsrSettings&) {});
    const auto [hits, faded] = expectConfidence(
        r, [](uint32_t, uint32_t, glm::vec2) { return 1.0f; }, 1e-3f);
    EXPECT_GT(hits, 2000u);
    EXPECT_EQ(faded, 0u);
}

TEST_F(GpuTest, SsrEdgeFadeFollowsTheDistanceToTheBorder) {
    const auto r = renderWith(context(), [](passes::SsrSettings& s) { s.edgeFade = 0.4f; });
    const auto [hits, faded] = expectConfidence(
        r,
        [](uint32_t, uint32_t, glm::vec2 uv) {
            const glm::vec2 d = glm::min(uv, 1.0f - uv);
            return std::clamp(std::min(d.x, d.y) / 0.4f, 0.0f, 1.0f);
        },
        2e-3f);
    EXPECT_GT(faded, 100u) << "hits near the border must fade";
    EXPECT_GT(hits, faded);
}

TEST_F(GpuTest, SsrDistanceFadeFollowsTheHitDistance) {
    const auto r = renderWith(context(), [](passes::SsrSettings& s) {
        s.maxDistance = 4.0f;
        s.distanceFade = 0.5f;
    });
    const auto [hits, faded] = expectConfidence(
        r,
        [&r](uint32_t x, uint32_t y, glm::vec2 hitUv) {
            const glm::vec2 uv =
                (glm::vec2(float(x), float(y)) + 0.5f) / glm::vec2(r.depth.width, r.depth.height);
            const float d = glm::length(viewPosition(r, hitUv) - viewPosition(r, uv));
            return std::clamp((4.0f - d) / 2.0f, 0.0f, 1.0f);
        },
        2e-2f);
    EXPECT_GT(faded, 100u) << "far hits must fade";
    EXPECT_GT(hits, faded);
}

TEST_F(GpuTest, SsrTowardCameraFadeFollowsTheReflectionDirection) {
    // Low, close to the sphere: its lower half reflects the floor in front of it, toward the camera.
    scene::Scene temple = scene::makeTempleScene();
    temple.camera.position = {3.5f, 0.6f, 4.5f};
    temple.camera.target = {2.3f, 0.7f, 0.9f};
    const auto r = renderWith(
        context(), [](passes::SsrSettings& s) { s.towardCameraFade = 0.3f; }, temple);
    const auto [hits, faded] = expectConfidence(
        r,
        [&r](uint32_t x, uint32_t y, glm::vec2) {
            return 1.0f - smoothstep(0.0f, 0.3f, reflectionDirection(r, x, y).z);
        },
        3e-2f);
    EXPECT_GT(faded, 20u) << "hits of rays toward the camera (the sphere) must fade";
    EXPECT_GT(hits, faded);
}

TEST_F(GpuTest, SsrTracesRaysTowardTheCameraOnlyWhenAsked) {
    const auto on = renderWith(context(), [](passes::SsrSettings&) {});
    const auto off = renderWith(context(), [](passes::SsrSettings& s) { s.traceTowardCamera = false; });
    std::size_t notTracedOn = 0, notTracedOff = 0, tracedNow = 0;
    for (uint32_t y = 0; y < on.hits.height; ++y)
        for (uint32_t x = 0; x < on.hits.width; ++x) {
            notTracedOn += statusAt(on, x, y) == SsrStatus::NotTraced;
            if (statusAt(off, x, y) == SsrStatus::NotTraced) {
                ++notTracedOff;
                EXPECT_EQ(confidenceAt(off, x, y), 0.0f);
                tracedNow += statusAt(on, x, y) == SsrStatus::Hit || statusAt(on, x, y) == SsrStatus::Miss;
            }
        }
    EXPECT_EQ(notTracedOn, 0u);
    EXPECT_GT(notTracedOff, 200u) << "the sphere's centre reflects toward the camera";
    EXPECT_EQ(tracedNow, notTracedOff);
}

TEST_F(GpuTest, SsrRoughnessCutOffDecidesWhatIsTraced) {
    const float cutOff = 0.12f; // the floor's slabs are 0.04 .. 0.20
    const auto r = renderWith(context(), [&](passes::SsrSettings& s) { s.maxRoughness = cutOff; });
    std::size_t traced = 0, cut = 0, wrong = 0;
    for (uint32_t y = 0; y < r.hits.height; ++y)
        for (uint32_t x = 0; x < r.hits.width; ++x) {
            float nm[4];
            io::texelAsFloat4(r.normalMask, x, y, nm);
            if (nm[3] <= 0.0f)
                continue;
            const bool tooRough = 1.0f - nm[3] > cutOff;
            const bool notTraced = statusAt(r, x, y) == SsrStatus::NotReflective;
            cut += tooRough;
            traced += !tooRough;
            wrong += tooRough != notTraced;
        }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(cut, 1000u);
    EXPECT_GT(traced, 1000u);
}

// The article's clip-space window swallows silhouettes far away: on the ground truth it
// reports more false hits than the view-space default (docs/QUALITY.md).
TEST_F(GpuTest, SsrViewSpaceThicknessHasFewerFalseHitsThanClipSpace) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto view = renderWith(context(), [](passes::SsrSettings&) {});
    const auto clip = renderWith(context(), [](passes::SsrSettings& s) {
        s.thicknessMode = passes::SsrThickness::ClipSpace;
        s.maxThickness = 0.001f;
    });
    RenderOptions o;
    o.capture = true;
    const auto truth = glint::testing::buildMirrorTruth(context(), temple, view, o);
    const auto mView = glint::testing::measureQuality(truth, view.hits, view.ssrReflection);
    const auto mClip = glint::testing::measureQuality(truth, clip.hits, clip.ssrReflection);
    EXPECT_LT(mView.falseHitShare() * 2.0, mClip.falseHitShare());
    EXPECT_GE(mView.hitShare(), glint::testing::kMinHitShare);
}

// The depth-plane test (SsrSettings::depthPlaneTest) hits the one-pixel rows of
// surfaces the view sees edge-on, which a test against the texel-centre depth misses
// (docs/QUALITY.md): on the ground truth it adds hits within 1.5 px, adds no false hits
// and loses (almost) none of the hits found without it.
TEST_F(GpuTest, SsrDepthPlaneTestHitsSurfacesSeenEdgeOn) {
    const scene::Scene temple = scene::makeTempleScene();
    std::optional<glint::testing::MirrorTruth> truth;
    for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const auto on = renderWith(context(), [tracer](passes::SsrSettings& s) { s.tracer = tracer; });
        const auto off = renderWith(context(), [tracer](passes::SsrSettings& s) {
            s.tracer = tracer;
            s.depthPlaneTest = false;
        });
        if (!truth) {
            RenderOptions o;
            o.capture = true;
            truth = glint::testing::buildMirrorTruth(context(), temple, on, o);
        }
        const auto mOn = glint::testing::measureQuality(*truth, on.hits, on.ssrReflection);
        const auto mOff = glint::testing::measureQuality(*truth, off.hits, off.ssrReflection);
        // Visible-truth pixels hit within 1.5 px without the test but not with it.
        std::size_t lost = 0;
        const glm::vec2 size(float(truth->width), float(truth->height));
        auto within = [&](const RenderResult& r, uint32_t x, uint32_t y) {
            const float* h = r.hits.texel<float>(x, y);
            return h[2] == float(SsrStatus::Hit) &&
                   glm::length(glm::vec2(h[0], h[1]) * size - truth->at(x, y).truePixel) <= 1.5f;
        };
        for (uint32_t y = 0; y < truth->height; ++y)
            for (uint32_t x = 0; x < truth->width; ++x)
                lost += truth->at(x, y).kind == glint::testing::TruthKind::Visible && within(off, x, y) &&
                        !within(on, x, y);
        std::printf(
            "[ depth plane ] %s: hits within 1.5 px %zu -> %zu of %zu, false hits %zu -> %zu, lost %zu\n",
            passes::tracerName(tracer), mOff.hitsWithin, mOn.hitsWithin, mOn.visible, mOff.falseHits,
            mOn.falseHits, lost);
        EXPECT_GE(mOn.hitsWithin, mOff.hitsWithin + 40);
        EXPECT_LE(mOn.falseHits, mOff.falseHits + mOn.skyOrOffScreen / 1000);
        EXPECT_LE(lost, mOn.visible / 500);
    }
}
