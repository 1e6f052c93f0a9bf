// Hi-Z pyramid against a CPU min reduction (even and odd sizes), and the Hi-Z tracer
// against the linear tracer.
#include "golden_image.h"
#include "gpu_test.h"
#include "hiz_reference.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <tuple>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::Pipeline;

namespace {

glint::testing::RenderOptions hizOptions(uint32_t w, uint32_t h) {
    glint::testing::RenderOptions o;
    o.width = w;
    o.height = h;
    // The article's settings: these tests check the published algorithm and its CPU reference.
    passes::SsrSettings s = passes::SsrSettings::article();
    s.tracer = passes::SsrTracer::HiZ;
    o.ssr = s;
    o.capture = true;
    return o;
}

} // namespace

// Both builds against the CPU reduction, bit for bit: even sizes, odd sizes, sizes whose
// odd levels come late (2160 -> 135 at level 4) and sizes small enough that the single
// dispatch has no levels beyond its shared-memory ones.
TEST_F(GpuTest, HiZPyramidMatchesCpuMinReduction) {
    for (auto [w, h, build] : {std::tuple{1280u, 720u, passes::HiZBuild::SingleDispatch},
                               std::tuple{1279u, 719u, passes::HiZBuild::SingleDispatch},
                               std::tuple{1280u, 540u, passes::HiZBuild::SingleDispatch},
                               std::tuple{97u, 61u, passes::HiZBuild::SingleDispatch},
                               std::tuple{1279u, 719u, passes::HiZBuild::PerLevel}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " " + passes::hiZBuildName(build));
        auto options = hizOptions(w, h);
        options.hizBuild = build;
        const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        const auto expected = glint::testing::buildPyramid(glint::testing::fromHost(r.depth));
        ASSERT_EQ(r.hizLevels.size(), expected.size());
        for (std::size_t level = 0; level < expected.size(); ++level) {
            const auto gpuLevel = glint::testing::fromHost(r.hizLevels[level]);
            ASSERT_EQ(gpuLevel.width, expected[level].width) << "level " << level;
            ASSERT_EQ(gpuLevel.height, expected[level].height) << "level " << level;
            std::size_t wrong = 0, first = SIZE_MAX;
            for (std::size_t i = 0; i < gpuLevel.texels.size(); ++i)
                if (gpuLevel.texels[i] != expected[level].texels[i]) {
                    ++wrong;
                    first = std::min(first, i);
                }
            EXPECT_EQ(wrong, 0u) << "level " << level << ": " << wrong << " texels differ, the first at ("
                                 << (wrong ? first % gpuLevel.width : 0) << ", "
                                 << (wrong ? first / gpuLevel.width : 0)
                                 << "): " << (wrong ? gpuLevel.texels[first] : 0.0f) << " instead of "
                                 << (wrong ? expected[level].texels[first] : 0.0f);
        }
        // The property tracing relies on: no level is ever farther than a level-0 texel
        // whose centre lies inside its cell (nothing leaks at odd sizes).
        const auto& base = expected[0];
        std::size_t leaks = 0;
        for (std::size_t level = 1; level < expected.size(); ++level) {
            const auto& l = expected[level];
            for (uint32_t y = 0; y < base.height; ++y)
                for (uint32_t x = 0; x < base.width; ++x) {
                    const uint32_t cx = std::min(l.width - 1, uint32_t((x + 0.5) / base.width * l.width));
                    const uint32_t cy = std::min(l.height - 1, uint32_t((y + 0.5) / base.height * l.height));
                    leaks += l.at(cx, cy) > base.at(x, y);
                }
        }
        EXPECT_EQ(leaks, 0u);
    }
}

namespace {

// Hit/miss agreement picture: both hit (green), both miss (dark), only linear hits
// (red), only Hi-Z hits (blue), both hit but more than `pixels` apart (yellow).
io::Rgba8Image agreementPicture(const gpu::HostImage& linear, const gpu::HostImage& hiz, float pixels) {
    io::Rgba8Image out{linear.width, linear.height,
                       std::vector<uint8_t>(std::size_t(linear.width) * linear.height * 4)};
    for (uint32_t y = 0; y < linear.height; ++y)
        for (uint32_t x = 0; x < linear.width; ++x) {
            const float* l = linear.texel<float>(x, y);
            const float* h = hiz.texel<float>(x, y);
            uint8_t* p = out.at(x, y);
            const bool lh = l[2] == 3.0f, hh = h[2] == 3.0f;
            const bool far = lh && hh &&
                             (std::abs(l[0] - h[0]) * linear.width > pixels ||
                              std::abs(l[1] - h[1]) * linear.height > pixels);
            const uint8_t c[4] = {uint8_t(far         ? 255
                                          : lh && !hh ? 230
                                                      : 20),
                                  uint8_t(far        ? 230
                                          : lh && hh ? 200
                                                     : 20),
                                  uint8_t(!lh && hh ? 230 : 20), 255};
            std::copy(c, c + 4, p);
            if (l[2] <= 1.0f && h[2] <= 1.0f)
                p[0] = p[1] = p[2] = 0;
        }
    return out;
}

} // namespace

// With a cap that reaches the screen edge, Hi-Z finds what linear-v2 finds.
TEST_F(GpuTest, HiZAgreesWithLinearTracer) {
    for (auto [w, h] : {std::pair{1920u, 1080u}, std::pair{1279u, 719u}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        auto options = hizOptions(w, h);
        options.ssr->maxIterations = int(w + h) * 2; // linear reaches any screen edge; Hi-Z needs far fewer
        const auto hiz = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        options.ssr->tracer = passes::SsrTracer::LinearV2;
        const auto linear = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        std::size_t reflective = 0, agree = 0, onlyLinear = 0, onlyHiz = 0, apart = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                const float* l = linear.hits.texel<float>(x, y);
                const float* z = hiz.hits.texel<float>(x, y);
                if (l[2] == 0.0f)
                    continue;
                ++reflective;
                const bool lh = l[2] == 3.0f, zh = z[2] == 3.0f;
                if (lh != zh) {
                    (lh ? onlyLinear : onlyHiz)++;
                } else if (lh && (std::abs(l[0] - z[0]) * w > 2.0f || std::abs(l[1] - z[1]) * h > 2.0f)) {
                    ++apart;
                } else {
                    ++agree;
                }
            }
        const double agreement = double(agree) / double(reflective);
        std::printf(
            "[ hi-z vs linear ] %ux%u: %zu of %zu reflective pixels agree (%.3f %%); only linear hits %zu, "
            "only Hi-Z hits %zu, hits more than 2 px apart %zu\n",
            w, h, agree, reflective, agreement * 100.0, onlyLinear, onlyHiz, apart);
        // The rest is always reported as a picture.
        const std::string name = "hiz_vs_linear_" + std::to_string(w) + "x" + std::to_string(h);
        std::filesystem::create_directories(GLINT_TEST_OUTPUT_DIR);
        io::writePng(std::string(GLINT_TEST_OUTPUT_DIR) + "/" + name + ".png",
                     agreementPicture(linear.hits, hiz.hits, 2.0f));
        std::printf("[ hi-z vs linear ] difference picture: %s/%s.png\n", GLINT_TEST_OUTPUT_DIR,
                    name.c_str());
        if (agreement < 0.99) {
            ADD_FAILURE() << "Hi-Z and linear-v2 agree on " << agreement * 100.0
                          << " % of reflective pixels; see " << GLINT_TEST_OUTPUT_DIR << "/" << name
                          << ".png";
        }
    }
}

// The GPU Hi-Z tracer follows the CPU reference of the same algorithm (which also guards
// the workaround for lavapipe's textureSize(): with it the two diverged on 9 % of pixels).
TEST_F(GpuTest, HiZTracerAgreesWithCpuReference) {
    for (auto [w, h] : {std::pair{320u, 180u}, std::pair{319u, 179u}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        const auto options = hizOptions(w, h);
        const auto r = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        const auto pyramid = glint::testing::buildPyramid(glint::testing::fromHost(r.depth));
        const auto reference =
            glint::testing::traceHiZReference(pyramid, r.depth, r.normalMask, r.uniforms, *options.ssr);
        const auto c = glint::testing::compareHits(reference, r.hits, 1.0f);
        std::printf("[ hi-z reference ] %ux%u: %zu of %zu reflective pixels agree (%.3f %%)\n", w, h,
                    c.agreeing, c.reflective, c.agreement() * 100.0);
        EXPECT_GE(c.agreement(), 0.99)
            << c.statusMismatch << " hit/miss and " << c.positionMismatch << " position mismatches";
    }
}
