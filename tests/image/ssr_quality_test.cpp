// SSR against the mirror-camera ground truth (ssr_ground_truth.h): every tracer must
// find the true reflected point, and not report hits where the truth is sky or
// off-screen. The same check must fail for sabotaged tracers (never hits, hits shifted
// by 2 px, thickness 100x too large), so the thresholds are shown to mean something.
#include "gpu_test.h"
#include "io/png.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_ground_truth.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

using namespace glint;
using glint::testing::GpuTest;
using glint::testing::Pipeline;
using glint::testing::RenderOptions;
using glint::testing::RenderResult;
using passes::SsrTracer;

namespace {

RenderOptions qualityOptions(SsrTracer tracer, uint32_t width = 320, uint32_t height = 180) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.capture = true;
    passes::SsrSettings s;
    s.tracer = tracer;
    o.ssr = s;
    return o;
}

std::string describe(const glint::testing::QualityMetrics& m) {
    char text[400];
    std::snprintf(
        text, sizeof text,
        "visible %zu: within 1.5 px %.2f %%, wrong %zu, missed %zu; sky/off-screen %zu: false hits %.2f "
        "%%; occluded %zu (hit %zu); colour error %.1f (best %.1f), within 8/255 %.1f %% (best %.1f %%)",
        m.visible, m.hitShare() * 100.0, m.hitsWrong, m.visibleMissed, m.skyOrOffScreen,
        m.falseHitShare() * 100.0, m.occluded, m.occludedHits, m.meanColorError, m.bestMeanColorError,
        m.colorWithin8 * 100.0, m.bestColorWithin8 * 100.0);
    return text;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines)
        s += l + "; ";
    return s;
}

// Sabotage applied to a real hit buffer.
gpu::HostImage neverHit(gpu::HostImage hits) {
    for (uint32_t y = 0; y < hits.height; ++y)
        for (uint32_t x = 0; x < hits.width; ++x) {
            float* h = reinterpret_cast<float*>(hits.bytes.data() +
                                                (std::size_t(y) * hits.width + x) * hits.bytesPerTexel);
            if (h[2] == float(passes::SsrStatus::Hit))
                h[2] = float(passes::SsrStatus::Miss);
        }
    return hits;
}

gpu::HostImage shiftedBy2Pixels(gpu::HostImage hits) {
    for (uint32_t y = 0; y < hits.height; ++y)
        for (uint32_t x = 0; x < hits.width; ++x) {
            float* h = reinterpret_cast<float*>(hits.bytes.data() +
                                                (std::size_t(y) * hits.width + x) * hits.bytesPerTexel);
            h[0] += 2.0f / float(hits.width);
        }
    return hits;
}

} // namespace

TEST_F(GpuTest, SsrFindsTheTrueMirrorReflection) {
    const scene::Scene temple = scene::makeTempleScene();
    for (SsrTracer tracer : {SsrTracer::LinearV2, SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        const RenderOptions options = qualityOptions(tracer);
        const RenderResult r = glint::testing::renderScene(context(), temple, options);
        const auto truth = glint::testing::buildMirrorTruth(context(), temple, r, options);
        const auto m = glint::testing::measureQuality(truth, r.hits, r.ssrReflection);
        std::printf("[ quality ] %s: %s\n", passes::tracerName(tracer), describe(m).c_str());
        const auto failures = glint::testing::qualityFailures(m);
        EXPECT_TRUE(failures.empty()) << joined(failures) << "\n" << describe(m);
    }
}

TEST_F(GpuTest, SsrGroundTruthCheckFailsForSabotagedTracers) {
    const scene::Scene temple = scene::makeTempleScene();
    const RenderOptions options = qualityOptions(SsrTracer::LinearV2);
    const RenderResult r = glint::testing::renderScene(context(), temple, options);
    const auto truth = glint::testing::buildMirrorTruth(context(), temple, r, options);
    ASSERT_TRUE(
        glint::testing::qualityFailures(glint::testing::measureQuality(truth, r.hits, r.ssrReflection))
            .empty());

    const auto never = glint::testing::measureQuality(truth, neverHit(r.hits), {});
    EXPECT_FALSE(glint::testing::qualityFailures(never).empty())
        << "a tracer that never hits: " << describe(never);
    const auto shifted = glint::testing::measureQuality(truth, shiftedBy2Pixels(r.hits), {});
    EXPECT_FALSE(glint::testing::qualityFailures(shifted).empty())
        << "a tracer shifted by 2 px: " << describe(shifted);

    RenderOptions thick = options;
    thick.ssr->maxThickness *= 100.0f;
    const RenderResult t = glint::testing::renderScene(context(), temple, thick);
    const auto tooThick = glint::testing::measureQuality(truth, t.hits, t.ssrReflection);
    EXPECT_FALSE(glint::testing::qualityFailures(tooThick).empty())
        << "thickness 100x too large: " << describe(tooThick);
    std::printf(
        "[ sabotage ] never hits: %s\n[ sabotage ] shifted 2 px: %s\n[ sabotage ] thickness x100: %s\n",
        describe(never).c_str(), describe(shifted).c_str(), describe(tooThick).c_str());
}

// Report mode (not a CI check): GLINT_QUALITY_REPORT=DIR writes the figures at
// 1280x720 for every tracer and three thickness values as a Markdown table, plus the
// colour-coded error images, into DIR (docs/QUALITY.md and docs/quality/ come from it).
TEST_F(GpuTest, SsrQualityReport) {
    const char* dir = std::getenv("GLINT_QUALITY_REPORT");
    if (!dir)
        GTEST_SKIP() << "set GLINT_QUALITY_REPORT=DIR to write the 1280x720 quality report";
    const scene::Scene temple = scene::makeTempleScene();
    const std::string out(dir);
    uint32_t width = 1280, height = 720; // GLINT_QUALITY_SIZE=WxH for a quicker look
    if (const char* size = std::getenv("GLINT_QUALITY_SIZE")) {
        ASSERT_EQ(std::sscanf(size, "%ux%u", &width, &height), 2) << "GLINT_QUALITY_SIZE must be WxH";
    }
    FILE* table = std::fopen((out + "/quality.md").c_str(), "w");
    ASSERT_NE(table, nullptr) << "cannot write " << out << "/quality.md";
    std::fprintf(
        table, "| tracer | settings | thickness | visible truth | hits within 1.5 px | wrong hits | missed | "
               "sky/off-screen truth | false hits | occluded (hit) | colour error | within 8/255 |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    struct Configuration {
        std::string name;
        passes::SsrSettings settings;
        bool sweep; // every tracer and three thicknesses; otherwise linear-v2 and hiz at x1
    };
    std::vector<Configuration> configurations;
    configurations.push_back({"article", passes::SsrSettings::article(), true});
    configurations.push_back({"glint", passes::SsrSettings{}, true});
    auto ablation = [&](const std::string& name, auto change) {
        passes::SsrSettings s;
        change(s);
        configurations.push_back({name, s, false});
    };
    ablation("glint, no crossing test", [](passes::SsrSettings& s) { s.crossingTest = false; });
    ablation("glint, no depth-plane test", [](passes::SsrSettings& s) { s.depthPlaneTest = false; });
    // Issue #12's performance settings (lavapipe's subgroups have 8 lanes).
    ablation("glint, early exit K=2", [](passes::SsrSettings& s) { s.minTraceOccupancy = 2; });
    ablation("glint, early exit K=4", [](passes::SsrSettings& s) { s.minTraceOccupancy = 4; });
    ablation("glint, half resolution", [](passes::SsrSettings& s) { s.halfResolution = true; });
    ablation("glint, no back-face rejection", [](passes::SsrSettings& s) { s.rejectBackFaces = false; });
    ablation("glint, minAdvance 0", [](passes::SsrSettings& s) { s.minAdvance = 0.0f; });
    ablation("glint, minAdvance 2", [](passes::SsrSettings& s) { s.minAdvance = 2.0f; });
    ablation("glint, rays toward the camera not traced",
             [](passes::SsrSettings& s) { s.traceTowardCamera = false; });
    ablation("glint guards, article's clip-space thickness", [](passes::SsrSettings& s) {
        s.thicknessMode = passes::SsrThickness::ClipSpace;
        s.maxThickness = 0.001f;
    });
    // GLINT_QUALITY_ONLY=NAME: only the configuration of that name (a quicker look).
    if (const char* only = std::getenv("GLINT_QUALITY_ONLY"))
        std::erase_if(configurations, [only](const Configuration& c) { return c.name != only; });
    std::optional<glint::testing::MirrorTruth> truth;
    for (const Configuration& c : configurations)
        for (SsrTracer tracer :
             {SsrTracer::LinearV0, SsrTracer::LinearV1, SsrTracer::LinearV2, SsrTracer::HiZ})
            for (float scale : {0.25f, 1.0f, 4.0f}) {
                if (!c.sweep &&
                    (scale != 1.0f || tracer == SsrTracer::LinearV0 || tracer == SsrTracer::LinearV1))
                    continue;
                RenderOptions options = qualityOptions(tracer, width, height);
                options.ssr = c.settings;
                options.ssr->tracer = tracer;
                options.ssr->maxThickness *= scale;
                const RenderResult r = glint::testing::renderScene(context(), temple, options);
                if (!truth)
                    truth = glint::testing::buildMirrorTruth(context(), temple, r, options);
                const auto m = glint::testing::measureQuality(*truth, r.hits, r.ssrReflection);
                std::fprintf(table,
                             "| %s | %s | %s %g | %zu | %.2f %% | %zu | %zu | %zu | %.2f %% | %zu (%zu) | "
                             "%.1f (best %.1f) | "
                             "%.1f %% |\n",
                             passes::tracerName(tracer), c.name.c_str(),
                             options.ssr->thicknessMode == passes::SsrThickness::ClipSpace ? "clip" : "view",
                             double(options.ssr->maxThickness), m.visible, m.hitShare() * 100.0, m.hitsWrong,
                             m.visibleMissed, m.skyOrOffScreen, m.falseHitShare() * 100.0, m.occluded,
                             m.occludedHits, m.meanColorError, m.bestMeanColorError, m.colorWithin8 * 100.0);
                std::fflush(table);
                const bool picture = c.sweep && (tracer == SsrTracer::LinearV2 || tracer == SsrTracer::HiZ) &&
                                     (scale == 1.0f || tracer == SsrTracer::LinearV2);
                if (picture) {
                    const auto image = glint::testing::qualityErrorImage(*truth, r.hits, r.image);
                    char name[128];
                    std::snprintf(name, sizeof name, "/errors_%s_%s_x%g.png", c.name.c_str(),
                                  passes::tracerName(tracer), double(scale));
                    io::writePng(out + name, image);
                }
            }
    std::fclose(table);
}
