// docs/PASSES.md's worked example, the vignette pass, tested on lavapipe with validation:
// on a known HDR input every texel must be the shader's formula of its input (a pass that
// did nothing, or the wrong thing, fails), and added to both pipelines through SceneFrame
// it runs between SSR and Composite and darkens the corners only.
#include "common/formats.h"
#include "common/scene_frame.h"
#include "gpu/image.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "graph/pass_context.h"
#include "io/image_convert.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "test_passes.h"

#include <algorithm>
#include <cmath>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

// vignette.comp's falloff, in double precision.
double falloff(uint32_t x, uint32_t y, uint32_t w, uint32_t h, const passes::VignetteSettings& s) {
    const double u = (x + 0.5) / w - 0.5, v = (y + 0.5) / h - 0.5;
    const double r = std::sqrt(u * u + v * v) * 1.41421356;
    const double t = std::clamp((r - s.radius) / (1.0 - s.radius), 0.0, 1.0);
    return 1.0 - s.strength * t * t * (3.0 - 2.0 * t);
}

} // namespace

TEST_F(GpuTest, VignetteWritesTheShadersFormulaOfItsInput) {
    auto& ctx = context();
    constexpr uint32_t kW = 64, kH = 36;
    const float input[4] = {2.0f, 1.0f, 0.25f, 1.0f}; // HDR: above 1 in red
    const passes::VignetteSettings settings{.strength = 0.75f, .radius = 0.25f};
    gpu::Image result(ctx, {"result", passes::kSceneColorFormat, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const passes::VignettePass vignette(ctx);
    RenderGraph g({kW, kH});
    TextureHandle color = g.createTexture("color", {passes::kSceneColorFormat});
    g.addPass(
        "fill", PassKind::Transfer, [&](PassBuilder& b) { color = b.copyDestination(color); },
        [&, color](PassContext& pc) {
            VkClearColorValue value{};
            std::copy(input, input + 4, value.float32);
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(pc.cmd(), pc.image(color).handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                 &value, 1, &range);
        });
    const TextureHandle dark = vignette.addTo(g, {.color = color}, settings).color;
    auto out = g.importTexture("result", result, ImportedState::leftForTransferRead());
    glint::testing::addCopyOut(g, dark, out);
    GraphExecutor executor(ctx);
    executor.execute(g);
    const auto pixels = gpu::readImage(ctx, result, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            float t[4];
            io::texelAsFloat4(pixels, x, y, t);
            const double f = falloff(x, y, kW, kH, settings);
            for (int c = 0; c < 3; ++c)
                wrong += std::abs(t[c] - input[c] * f) > 2e-3 * input[c] + 1e-4; // half-float rounding
            wrong += t[3] != 1.0f;
        }
    EXPECT_EQ(wrong, 0u);
    float corner[4], centre[4];
    io::texelAsFloat4(pixels, 0, 0, corner);
    io::texelAsFloat4(pixels, kW / 2, kH / 2, centre);
    EXPECT_EQ(centre[0], 2.0f) << "inside the radius the picture is unchanged";
    EXPECT_LT(corner[0], 2.0f * 0.35f) << "the corners are darkened by close to `strength`";
}

TEST_F(GpuTest, VignetteAddedToBothPipelinesDarkensOnlyTheCorners) {
    for (auto pipeline : {passes::PipelineKind::Deferred, passes::PipelineKind::Forward}) {
        glint::testing::RenderOptions options;
        options.pipeline = pipeline;
        options.width = 160;
        options.height = 90;
        options.ssr = passes::SsrSettings{};
        const auto plain = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        options.vignette = passes::VignetteSettings{.strength = 0.8f, .radius = 0.4f};
        const auto dark = glint::testing::renderScene(context(), scene::makeTempleScene(), options);
        const char* name = pipeline == passes::PipelineKind::Deferred ? "deferred" : "forward";

        std::vector<std::string> order;
        for (const auto& t : dark.timings)
            order.push_back(t.name);
        const auto at = [&](const char* pass) { return std::find(order.begin(), order.end(), pass); };
        ASSERT_NE(at("vignette"), order.end()) << name;
        EXPECT_LT(at("ssr-composite"), at("vignette")) << name << ": the vignette runs on SSR's result";
        EXPECT_LT(at("vignette"), at("composite")) << name << ": and before Composite";

        uint64_t cornerPlain = 0, cornerDark = 0, centreDiff = 0;
        for (uint32_t y = 0; y < options.height; ++y)
            for (uint32_t x = 0; x < options.width; ++x) {
                const bool corner = (x < 16 || x >= options.width - 16) && (y < 9 || y >= options.height - 9);
                const bool centre = std::abs(int(x) - 80) < 20 && std::abs(int(y) - 45) < 10;
                for (int c = 0; c < 3; ++c) {
                    const int a = plain.image.pixels[(y * options.width + x) * 4 + c];
                    const int b = dark.image.pixels[(y * options.width + x) * 4 + c];
                    if (corner) {
                        cornerPlain += a;
                        cornerDark += b;
                    }
                    if (centre)
                        centreDiff += std::abs(a - b);
                }
            }
        EXPECT_LT(double(cornerDark), 0.7 * double(cornerPlain)) << name << ": corners must get darker";
        EXPECT_EQ(centreDiff, 0u) << name << ": inside the radius nothing changes";
    }
}
