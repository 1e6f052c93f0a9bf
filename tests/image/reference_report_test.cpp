// Report mode (not a CI check): GLINT_REFERENCE_REPORT=DIR writes glint's SSR against
// the ray-traced reference as a Markdown table (reference.md), FLIP heat maps next to
// the truth classes, the SSR term and the reference's files, at 1280x720
// (GLINT_REFERENCE_SIZE=WxH to change), into DIR. docs/QUALITY.md's "Ray-traced
// reference" section and docs/quality/reference_* come from it.
#include "gpu_test.h"
#include "reference_comparison.h"
#include "reference_output.h"
#include "scene/builtin_scenes.h"

#include <cstdio>
#include <cstdlib>

using namespace glint;
using glint::testing::ComparisonGroup;
using glint::testing::GpuTest;
using glint::testing::ReflectionCase;
using glint::testing::RenderResult;

namespace {

constexpr uint32_t kGlossyFrames = 32; // the glossy chain's longest history (SsrGlossy::maxHistory)

passes::SsrSettings glossySsr() {
    passes::SsrSettings s;
    s.glossy.enabled = true;
    return s;
}

// The rows. A true mirror scene (reflective materials at roughness 0): SSR's miss
// fallback and the reference then agree on the sky, and every difference is the
// tracer's or screen space's. Then the scene's own roughness, against a mirror and
// against the GGX truth. Then glossy SSR (issue 11: GGX rays, temporal accumulation over
// kGlossyFrames frames of the static camera, denoise) against the GGX truth, at uniform
// floor and sphere roughness 0.1, 0.25 and 0.4 and at the scene's own, each next to
// mirror-only SSR against the same truth. Consecutive cases with the same reference
// share one trace.
std::vector<ReflectionCase> reportCases() {
    using reference::ReflectionModel;
    std::vector<ReflectionCase> cases{
        {"mirror, roughness 0", ReflectionModel::Mirror, 0.0f, 1, {}},
        {"mirror, scene roughness", ReflectionModel::Mirror, std::nullopt, 1, {}},
        {"GGX 256 spp, scene roughness", ReflectionModel::Ggx, std::nullopt, 256, {}},
        {"GGX 256 spp, scene roughness; glossy SSR", ReflectionModel::Ggx, std::nullopt, 256, glossySsr(),
         kGlossyFrames}};
    for (float roughness : {0.1f, 0.25f, 0.4f}) {
        char name[64];
        std::snprintf(name, sizeof name, "GGX 256 spp, roughness %.2f", double(roughness));
        cases.push_back({name, ReflectionModel::Ggx, roughness, 256, {}});
        cases.push_back({std::string(name) + "; glossy SSR", ReflectionModel::Ggx, roughness, 256,
                         glossySsr(), kGlossyFrames});
    }
    return cases;
}

bool sameReference(const ReflectionCase& a, const ReflectionCase& b) {
    return a.model == b.model && a.roughness == b.roughness && a.samples == b.samples;
}

void writeHeader(FILE* table) {
    std::fprintf(table,
                 "| reference | tracer | compared | visible (SSR hit) | visible error: SSR / best | visible "
                 "FLIP: SSR / best | visible missed: FLIP | sky: error / FLIP | can know: error / FLIP | "
                 "off-screen: error / FLIP | occluded (SSR hit): error / FLIP | cannot know: error / FLIP |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void writeRow(FILE* table, const std::string& name, const char* tracer,
              const glint::testing::ReferenceComparison& c) {
    using G = ComparisonGroup;
    auto share = [&](G g) { return c[g].pixels ? 100.0 * double(c[g].hits) / double(c[g].pixels) : 0.0; };
    auto figures = [&](G g) {
        char text[64];
        std::snprintf(text, sizeof text, "%zu: %.1f / %.3f", c[g].pixels, c[g].meanError, c[g].flipMean);
        return std::string(text);
    };
    std::fprintf(
        table,
        "| %s | %s | %zu | %zu (%.1f %%) | %.1f / %.1f | %.3f / %.3f | %zu: %.3f | %s | %s | %s | %zu "
        "(%.0f %%): %.1f / %.3f | %s |\n",
        name.c_str(), tracer, c[G::CanKnow].pixels + c[G::CannotKnow].pixels, c[G::Visible].pixels,
        share(G::Visible), c[G::Visible].meanError, c[G::Visible].bestMeanError, c[G::Visible].flipMean,
        c[G::Visible].bestFlipMean, c[G::VisibleMissed].pixels, c[G::VisibleMissed].flipMean,
        figures(G::Sky).c_str(), figures(G::CanKnow).c_str(), figures(G::OffScreen).c_str(),
        c[G::Occluded].pixels, share(G::Occluded), c[G::Occluded].meanError, c[G::Occluded].flipMean,
        figures(G::CannotKnow).c_str());
    std::fflush(table);
}

} // namespace

TEST_F(GpuTest, ReferenceComparisonReport) {
    const char* dir = std::getenv("GLINT_REFERENCE_REPORT");
    if (!dir)
        GTEST_SKIP() << "set GLINT_REFERENCE_REPORT=DIR to write the ray-traced reference comparison";
    uint32_t width = 1280, height = 720;
    if (const char* size = std::getenv("GLINT_REFERENCE_SIZE")) {
        ASSERT_EQ(std::sscanf(size, "%ux%u", &width, &height), 2) << "GLINT_REFERENCE_SIZE must be WxH";
    }
    const std::string out(dir);
    const scene::Scene temple = scene::makeTempleScene();
    FILE* table = std::fopen((out + "/reference.md").c_str(), "w");
    ASSERT_NE(table, nullptr) << "cannot write " << out << "/reference.md";
    writeHeader(table);
    const std::vector<ReflectionCase> cases = reportCases();
    reference::ReferenceFrame frame;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const ReflectionCase& rc = cases[k];
        const scene::Scene s =
            rc.roughness ? reference::withReflectiveRoughness(temple, *rc.roughness) : temple;
        const std::string slug = out + "/reference_" + std::to_string(k);
        const bool shared = k > 0 && sameReference(cases[k - 1], rc);
        if (!shared) {
            frame = glint::testing::traceReference(s, width, height, rc.model, rc.samples);
            reference::writeReferenceFiles(slug, frame);
        }
        if (!shared && rc.model == reference::ReflectionModel::Ggx) { // convergence: against a quarter
            const uint32_t fewer = std::max(1u, rc.samples / 4);
            const auto quarter = glint::testing::traceReference(s, width, height, rc.model, fewer);
            const double noise = io::computeFlip(reference::displayValues(frame.reflection),
                                                 reference::displayValues(quarter.reflection))
                                     .mean();
            std::fprintf(
                table,
                "| %s against %u spp (reference noise, whole frame) | | | | | FLIP %.4f | | | | | | |\n",
                rc.name.c_str(), fewer, noise);
        }
        for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
            const RenderResult r = glint::testing::renderCase(context(), s, width, height, rc, tracer);
            const auto c = glint::testing::compareWithReference(r, frame);
            writeRow(table, rc.name, passes::tracerName(tracer), c);
            io::writePng(slug + "_heat_" + passes::tracerName(tracer) + ".png",
                         glint::testing::comparisonHeatMap(c, frame));
            io::writePng(slug + "_ssr_" + passes::tracerName(tracer) + ".png",
                         reference::displayImage(c.ssrTerm));
        }
    }
    std::fclose(table);
}
