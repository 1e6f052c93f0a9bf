// The ray-traced reference (tools/reference) against the mirror-camera ground truth of
// the floor (ssr_ground_truth.h), and glint's SSR against the reference, with the pixels
// SSR cannot know (off-screen, occluded) kept apart from those where it can.
#include "gpu_test.h"
#include "reference_comparison.h"
#include "reference_output.h"
#include "reflection_reference.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "ssr_ground_truth.h"

#include <cstdio>
#include <cstdlib>

using namespace glint;
using glint::testing::ComparisonGroup;
using glint::testing::GpuTest;
using glint::testing::RenderOptions;
using glint::testing::RenderResult;
using glint::testing::TruthKind;
using reference::ReflectionTruth;

namespace {

struct FloorAgreement {
    std::size_t compared = 0, within = 0, sameTruth = 0;
    std::size_t confusion[5][5] = {}; // [fixture TruthKind][reference ReflectionTruth]
    double meanError = 0.0, maxError = 0.0;
    double withinShare() const { return compared ? double(within) / double(compared) : 0.0; }
    double truthShare() const { return compared ? double(sameTruth) / double(compared) : 0.0; }
};

bool sameTruth(TruthKind fixture, ReflectionTruth traced) {
    switch (fixture) {
    case TruthKind::Visible:
        return traced == ReflectionTruth::Visible;
    case TruthKind::Sky:
        return traced == ReflectionTruth::Sky;
    case TruthKind::OffScreen:
        return traced == ReflectionTruth::OffScreen;
    case TruthKind::Occluded:
        return traced == ReflectionTruth::Occluded;
    case TruthKind::NotFloor:
        break;
    }
    return false;
}

// Floor pixels of the fixture whose camera ray also hits the floor in the reference
// (silhouette pixels may differ by rasterization): the reference's reflection term
// against the mirror camera's colour, display-encoded 8-bit units.
FloorAgreement floorAgreement(const glint::testing::MirrorTruth& truth,
                              const reference::ReferenceFrame& frame, float tolerance) {
    FloorAgreement a;
    for (uint32_t y = 0; y < truth.height; ++y)
        for (uint32_t x = 0; x < truth.width; ++x) {
            const auto& t = truth.at(x, y);
            const std::size_t i = frame.index(x, y);
            if (t.kind == TruthKind::NotFloor || frame.truth[i] == ReflectionTruth::Background ||
                std::abs(frame.position[i].y) > 1e-3f)
                continue;
            const glm::vec3 d = glm::abs(glint::testing::displayValue(frame.reflection.pixels[i]) -
                                         glint::testing::displayValue(t.mirrorColor));
            const double e = std::max(d.x, std::max(d.y, d.z));
            ++a.compared;
            a.meanError += e;
            a.maxError = std::max(a.maxError, e);
            a.within += e <= tolerance;
            a.sameTruth += sameTruth(t.kind, frame.truth[i]);
            ++a.confusion[std::size_t(t.kind)][std::size_t(frame.truth[i])];
        }
    if (a.compared)
        a.meanError /= double(a.compared);
    return a;
}

// The stated tolerance: 2/255 per channel (display-encoded) on at least 97 % of the floor.
// What differs between the two: the G-buffer's 8-bit albedo, rasterized vs traced
// silhouettes of the reflected objects, float order of the projection.
constexpr float kFloorTolerance = 2.0f;
constexpr double kFloorWithinShare = 0.97;

} // namespace

TEST_F(GpuTest, ReferenceMirrorAgreesWithTheMirrorCameraGroundTruthOnTheFloor) {
    const scene::Scene temple = scene::makeTempleScene();
    const RenderOptions options = glint::testing::referenceCaptureOptions(320, 180, std::nullopt);
    const RenderResult main = glint::testing::renderScene(context(), temple, options);
    const auto truth = glint::testing::buildMirrorTruth(context(), temple, main, options);

    const auto mirror = glint::testing::traceReference(temple, 320, 180, reference::ReflectionModel::Mirror);
    const FloorAgreement a = floorAgreement(truth, mirror, kFloorTolerance);
    std::printf("[ reference ] floor: %zu pixels, mean error %.3f, max %.1f, within %.0f/255 %.2f %%, same "
                "truth class %.2f %%\n",
                a.compared, a.meanError, a.maxError, double(kFloorTolerance), a.withinShare() * 100.0,
                a.truthShare() * 100.0);
    for (int k = 1; k < 5; ++k)
        std::printf(
            "[ reference ] fixture %d: background %zu, visible %zu, sky %zu, off-screen %zu, occluded %zu\n",
            k, a.confusion[k][0], a.confusion[k][1], a.confusion[k][2], a.confusion[k][3], a.confusion[k][4]);
    EXPECT_GT(a.compared, 10000u);
    EXPECT_GE(a.withinShare(), kFloorWithinShare);
    EXPECT_LT(a.meanError, 1.0);
    EXPECT_GE(a.truthShare(), 0.97) << "visible/sky/off-screen/occluded as the fixture decides them";

    // The check means something: a slightly glossy floor (GGX, roughness 0.15) is not a mirror.
    const auto glossy = glint::testing::traceReference(reference::withReflectiveRoughness(temple, 0.15f), 320,
                                                       180, reference::ReflectionModel::Ggx, 16);
    const FloorAgreement g = floorAgreement(truth, glossy, kFloorTolerance);
    std::printf("[ reference ] glossy 0.15 as a mirror: within %.2f %%, mean error %.2f\n",
                g.withinShare() * 100.0, g.meanError);
    EXPECT_LT(g.withinShare(), kFloorWithinShare);
}

TEST_F(GpuTest, ReferenceComparisonKeepsWhatSsrCannotKnowApart) {
    const scene::Scene temple = scene::makeTempleScene();
    const auto frame = glint::testing::traceReference(temple, 320, 180, reference::ReflectionModel::Mirror);
    for (passes::SsrTracer tracer : {passes::SsrTracer::LinearV2, passes::SsrTracer::HiZ}) {
        SCOPED_TRACE(passes::tracerName(tracer));
        passes::SsrSettings settings;
        settings.tracer = tracer;
        const RenderResult r = glint::testing::renderScene(
            context(), temple, glint::testing::referenceCaptureOptions(320, 180, settings));
        const auto c = glint::testing::compareWithReference(r, frame);
        for (ComparisonGroup g :
             {ComparisonGroup::VisibleHit, ComparisonGroup::VisibleMissed, ComparisonGroup::Sky,
              ComparisonGroup::OffScreen, ComparisonGroup::Occluded})
            std::printf(
                "[ reference ] %s %s: %zu pixels, %zu hits, mean error %.2f (best %.2f), FLIP %.4f (best "
                "%.4f)\n",
                passes::tracerName(tracer), glint::testing::groupName(g), c[g].pixels, c[g].hits,
                c[g].meanError, c[g].bestMeanError, c[g].flipMean, c[g].bestFlipMean);
        const auto& can = c[ComparisonGroup::CanKnow];
        const auto& cannot = c[ComparisonGroup::CannotKnow];
        EXPECT_GT(c[ComparisonGroup::Visible].pixels, 5000u);
        EXPECT_GT(cannot.pixels, 500u);
        EXPECT_LT(c.mismatched, (can.pixels + cannot.pixels) / 20) << "camera rays and raster disagree";
        // On what it can know SSR is close to the truth; where it cannot, it is not.
        EXPECT_GT(double(c[ComparisonGroup::Visible].hits), 0.9 * double(c[ComparisonGroup::Visible].pixels));
        EXPECT_LT(can.flipMean, 0.5 * cannot.flipMean);
    }
}

// Glossy SSR (issue 11) against the GGX truth: at a uniform roughness of 0.25 the glossy
// chain, accumulated and denoised over 16 frames of the static camera, must be closer to
// the reference's GGX term than mirror-only SSR where the true reflection is on screen,
// and the pixels it cannot know must stay apart (and worse). Small: 320x180, 32 spp.
TEST_F(GpuTest, ReferenceGlossySsrIsCloserToTheGgxTruthThanMirrorSsr) {
    const scene::Scene s = reference::withReflectiveRoughness(scene::makeTempleScene(), 0.25f);
    const auto frame = glint::testing::traceReference(s, 320, 180, reference::ReflectionModel::Ggx, 32);
    glint::testing::ReflectionCase mirror{"mirror SSR", reference::ReflectionModel::Ggx, 0.25f, 32, {}};
    glint::testing::ReflectionCase glossy = mirror;
    glossy.name = "glossy SSR";
    glossy.ssr.glossy.enabled = true;
    glossy.frames = 16;
    const auto mirrorResult = glint::testing::compareWithReference(
        glint::testing::renderCase(context(), s, 320, 180, mirror, passes::SsrTracer::HiZ), frame);
    const auto glossyResult = glint::testing::compareWithReference(
        glint::testing::renderCase(context(), s, 320, 180, glossy, passes::SsrTracer::HiZ), frame);
    for (const auto* c : {&mirrorResult, &glossyResult})
        for (ComparisonGroup g : {ComparisonGroup::Visible, ComparisonGroup::Sky, ComparisonGroup::CanKnow,
                                  ComparisonGroup::CannotKnow})
            std::printf("[ reference ] GGX 0.25, %s, %s: %zu pixels, mean error %.2f, FLIP %.4f\n",
                        c == &mirrorResult ? "mirror SSR" : "glossy SSR", glint::testing::groupName(g),
                        (*c)[g].pixels, (*c)[g].meanError, (*c)[g].flipMean);
    // Measured on lavapipe (visible: mean error / FLIP): mirror SSR 44.8 / 0.455, glossy SSR
    // 32.4 / 0.382. The sky (most of the can-know pixels) is the pre-filtered environment in
    // both, 12 units off the lobe's Monte Carlo average: the split-sum sky, not the tracer.
    const auto& glossyVisible = glossyResult[ComparisonGroup::Visible];
    const auto& mirrorVisible = mirrorResult[ComparisonGroup::Visible];
    const auto& glossyCan = glossyResult[ComparisonGroup::CanKnow];
    EXPECT_EQ(glossyCan.pixels, mirrorResult[ComparisonGroup::CanKnow].pixels) << "same pixels compared";
    EXPECT_GT(glossyVisible.pixels, 5000u);
    EXPECT_LT(glossyVisible.meanError, 0.85 * mirrorVisible.meanError);
    EXPECT_LT(glossyVisible.flipMean, 0.92 * mirrorVisible.flipMean);
    EXPECT_LT(glossyCan.flipMean, mirrorResult[ComparisonGroup::CanKnow].flipMean);
    EXPECT_LT(glossyCan.flipMean, glossyResult[ComparisonGroup::CannotKnow].flipMean);
}
