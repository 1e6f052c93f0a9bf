// The SSR performance settings of issue #12 against the plain full-screen trace: tile
// classification and the batch of two change no pixel; the wave-level early exit only
// turns hits into misses (never moves one), and its cost on the ground truth is printed.
#include "gpu_test.h"
#include "io/image_convert.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_ground_truth.h"

#include <algorithm>
#include <cstdio>
#include <set>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::RenderOptions;
using glint::testing::RenderResult;
using passes::SsrStatus;
using passes::SsrTracer;

namespace {

template <class F> RenderResult renderWith(gpu::Context& context, SsrTracer tracer, F change) {
    RenderOptions o;
    o.capture = true;
    passes::SsrSettings s;
    s.tracer = tracer;
    change(s);
    o.ssr = s;
    return glint::testing::renderScene(context, scene::makeTempleScene(), o);
}

// Pixels (x, y) where the two images' texels differ in their first `channels` bytes.
std::size_t differingTexels(const gpu::HostImage& a, const gpu::HostImage& b, uint32_t bytes = 0) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.bytesPerTexel, b.bytesPerTexel);
    const uint32_t compared = bytes ? bytes : a.bytesPerTexel;
    std::size_t n = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            n += !std::equal(a.texel<uint8_t>(x, y), a.texel<uint8_t>(x, y) + compared,
                             b.texel<uint8_t>(x, y));
    return n;
}

SsrStatus statusOf(const RenderResult& r, uint32_t x, uint32_t y) {
    return SsrStatus(int(r.hits.texel<float>(x, y)[2]));
}

} // namespace

TEST_F(GpuTest, SsrTileClassificationTracesTheSameImage) {
    for (SsrTracer tracer : {SsrTracer::LinearV2, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const RenderResult full = renderWith(context(), tracer, [](auto& s) { s.classifyTiles = false; });
        const RenderResult tiled = renderWith(context(), tracer, [](auto& s) { s.classifyTiles = true; });
        EXPECT_EQ(full.image.pixels, tiled.image.pixels);
        EXPECT_EQ(differingTexels(full.ssrReflection, tiled.ssrReflection), 0u);
        EXPECT_EQ(differingTexels(full.hits, tiled.hits), 0u);
        EXPECT_EQ(full.statistics.tracedPixels, tiled.statistics.tracedPixels);
        EXPECT_EQ(full.statistics.hitPixels, tiled.statistics.hitPixels);
        EXPECT_EQ(full.statistics.totalSamples(), tiled.statistics.totalSamples());
        // The built-in view has sky and an untraced temple: some tiles must be skipped.
        const uint32_t all = ((320 + 7) / 8) * ((180 + 15) / 16);
        EXPECT_GT(tiled.tileArgumentsX, 0u);
        EXPECT_LT(tiled.tileArgumentsX, all);
        std::printf("[ tiles ] %s: %u of %u tiles traced\n", passes::tracerName(tracer), tiled.tileArgumentsX,
                    all);
    }
}

// The list holds exactly the tiles with a pixel that traces, each once; and every listed
// tile matters: the full-screen trace wrote something other than the untraced output
// (zero) there, so a list missing any tile would change the image the test above compares.
TEST_F(GpuTest, SsrTileListHoldsExactlyTheTilesThatTrace) {
    const RenderResult full =
        renderWith(context(), SsrTracer::LinearV2, [](auto& s) { s.classifyTiles = false; });
    const RenderResult tiled =
        renderWith(context(), SsrTracer::LinearV2, [](auto& s) { s.classifyTiles = true; });
    const passes::SsrSettings settings;
    const uint32_t tw = settings.workgroupWidth, th = settings.workgroupHeight;
    std::set<uint32_t> expected;
    for (uint32_t y = 0; y < tiled.normalMask.height; ++y)
        for (uint32_t x = 0; x < tiled.normalMask.width; ++x) {
            float nm[4];
            io::texelAsFloat4(tiled.normalMask, x, y, nm);
            const float roughness = 1.0f - nm[3];
            if (!(nm[3] <= 0.0f || roughness > settings.maxRoughness))
                expected.insert((x / tw) | (y / th) << 16);
        }
    ASSERT_EQ(tiled.tiles.size(), tiled.tileArgumentsX);
    const std::set<uint32_t> listed(tiled.tiles.begin(), tiled.tiles.end());
    EXPECT_EQ(listed.size(), tiled.tiles.size()) << "a tile is listed twice";
    EXPECT_EQ(listed, expected);
    for (uint32_t tile : listed) {
        const uint32_t x0 = (tile & 0xffffu) * tw, y0 = (tile >> 16) * th;
        bool written = false;
        for (uint32_t y = y0; y < std::min(y0 + th, full.hits.height); ++y)
            for (uint32_t x = x0; x < std::min(x0 + tw, full.hits.width); ++x)
                written = written || statusOf(full, x, y) != SsrStatus::NotReflective;
        EXPECT_TRUE(written) << "tile " << x0 / tw << "," << y0 / th << " holds no traced pixel";
    }
}

// Early exit only stops rays: a pixel still hitting hits at the same point, a changed
// pixel is a miss; the trace takes fewer samples. Its ground-truth cost is printed.
TEST_F(GpuTest, SsrEarlyExitOnlyTurnsHitsIntoMisses) {
    const scene::Scene temple = scene::makeTempleScene();
    for (SsrTracer tracer : {SsrTracer::LinearV2, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const RenderResult base = renderWith(context(), tracer, [](auto&) {});
        RenderOptions truthOptions;
        truthOptions.capture = true;
        truthOptions.ssr = passes::SsrSettings{};
        truthOptions.ssr->tracer = tracer;
        const auto truth = glint::testing::buildMirrorTruth(context(), temple, base, truthOptions);
        const auto baseQuality = glint::testing::measureQuality(truth, base.hits, base.ssrReflection);
        // lavapipe's subgroups have 8 lanes: 4 stops a subgroup once half its rays are done.
        for (uint32_t k : {2u, 4u, 8u}) {
            const RenderResult early =
                renderWith(context(), tracer, [k](auto& s) { s.minTraceOccupancy = k; });
            std::size_t lost = 0;
            for (uint32_t y = 0; y < base.hits.height; ++y)
                for (uint32_t x = 0; x < base.hits.width; ++x) {
                    const float* b = base.hits.texel<float>(x, y);
                    const float* e = early.hits.texel<float>(x, y);
                    if (SsrStatus(int(e[2])) == SsrStatus::Hit) {
                        ASSERT_EQ(SsrStatus(int(b[2])), SsrStatus::Hit) << x << "," << y;
                        ASSERT_EQ(b[0], e[0]) << x << "," << y;
                        ASSERT_EQ(b[1], e[1]) << x << "," << y;
                    } else if (e[2] != b[2]) {
                        ASSERT_EQ(SsrStatus(int(b[2])), SsrStatus::Hit) << x << "," << y;
                        ASSERT_EQ(SsrStatus(int(e[2])), SsrStatus::Miss) << x << "," << y;
                        ++lost;
                    }
                }
            EXPECT_EQ(base.statistics.tracedPixels, early.statistics.tracedPixels);
            EXPECT_EQ(base.statistics.hitPixels - early.statistics.hitPixels, lost);
            EXPECT_LT(early.statistics.totalSamples(), base.statistics.totalSamples());
            if (k == 8u) { // every subgroup stops when its first ray ends: hits must be lost
                EXPECT_GT(lost, 0u);
            }
            const auto q = glint::testing::measureQuality(truth, early.hits, early.ssrReflection);
            std::printf(
                "[ early exit ] %s K=%u: hits within 1.5 px %.2f %% (K=0: %.2f %%), false hits %.2f %% "
                "(%.2f %%), %zu hits lost, samples %.1f %% of K=0\n",
                passes::tracerName(tracer), k, q.hitShare() * 100.0, baseQuality.hitShare() * 100.0,
                q.falseHitShare() * 100.0, baseQuality.falseHitShare() * 100.0, lost,
                100.0 * double(early.statistics.totalSamples()) / double(base.statistics.totalSamples()));
        }
    }
}

// The batch of two takes the same samples in the same order as the batch of four, so it
// finds the same hits (the sample count differs only in the padded last batch).
TEST_F(GpuTest, SsrLinearBatchOfTwoFindsTheSameHits) {
    for (SsrTracer tracer : {SsrTracer::LinearV1, SsrTracer::LinearV2}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const RenderResult four = renderWith(context(), tracer, [](auto& s) { s.linearBatch = 4; });
        const RenderResult two = renderWith(context(), tracer, [](auto& s) { s.linearBatch = 2; });
        EXPECT_EQ(four.image.pixels, two.image.pixels);
        EXPECT_EQ(differingTexels(four.ssrReflection, two.ssrReflection), 0u);
        EXPECT_EQ(differingTexels(four.hits, two.hits, 3 * sizeof(float)), 0u); // uv and status
        EXPECT_EQ(four.statistics.hitPixels, two.statistics.hitPixels);
        EXPECT_GT(two.statistics.hitPixels, 0u);
    }
}

// Half resolution: the tile classification still changes nothing, a quarter of the rays
// are traced, and the upsampled result stays close to the full-resolution trace on the
// ground truth (its cost printed; docs/QUALITY.md has the 1280x720 figures). A plain
// nearest-quad copy of the hit points reached 74 % hits here and fails.
TEST_F(GpuTest, SsrHalfResolutionKeepsMostHitsOnTheGroundTruth) {
    const scene::Scene temple = scene::makeTempleScene();
    for (SsrTracer tracer : {SsrTracer::LinearV2, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const RenderResult full = renderWith(context(), tracer, [](auto&) {});
        const RenderResult half = renderWith(context(), tracer, [](auto& s) { s.halfResolution = true; });
        const RenderResult halfUntiled = renderWith(context(), tracer, [](auto& s) {
            s.halfResolution = true;
            s.classifyTiles = false;
        });
        EXPECT_EQ(half.image.pixels, halfUntiled.image.pixels);
        EXPECT_EQ(differingTexels(half.hits, halfUntiled.hits), 0u);
        RenderOptions truthOptions;
        truthOptions.capture = true;
        truthOptions.ssr = passes::SsrSettings{};
        truthOptions.ssr->tracer = tracer;
        const auto truth = glint::testing::buildMirrorTruth(context(), temple, full, truthOptions);
        const auto fullQuality = glint::testing::measureQuality(truth, full.hits, full.ssrReflection);
        const auto halfQuality = glint::testing::measureQuality(truth, half.hits, half.ssrReflection);
        std::printf("[ half resolution ] %s: hits within 1.5 px %.2f %% (full: %.2f %%), false hits %.2f %% "
                    "(%.2f %%), "
                    "colour error %.1f (%.1f), traced pixels %u (%u)\n",
                    passes::tracerName(tracer), halfQuality.hitShare() * 100.0,
                    fullQuality.hitShare() * 100.0, halfQuality.falseHitShare() * 100.0,
                    fullQuality.falseHitShare() * 100.0, halfQuality.meanColorError,
                    fullQuality.meanColorError, half.statistics.tracedPixels, full.statistics.tracedPixels);
        // A quarter of the rays (within the quads at the floor's edges, a few more).
        EXPECT_LT(half.statistics.tracedPixels, full.statistics.tracedPixels / 3);
        // Half resolution's own bar (the full-resolution one is 93 % hits): every pixel's hit
        // is interpolated from rays up to two pixels away, so fewer land within 1.5 px.
        EXPECT_GE(halfQuality.hitShare(), 0.80);
        EXPECT_LE(halfQuality.falseHitShare(), glint::testing::kMaxFalseHitShare);
        EXPECT_LE(halfQuality.meanColorError, 1.15 * fullQuality.meanColorError);
    }
}
