// glint-view's plain-data parts, without a window or device: option parsing (usage errors
// exit 2), swapchain format and present-mode choice, the orbit camera and the --cycle steps.
#include "camera.h"
#include "core/error.h"
#include "scripted_run.h"
#include "swapchain.h"
#include "view_options.h"

#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace glint;
using namespace glint::view;

namespace {

std::optional<int> parse(std::vector<std::string> args, ViewOptions& options) {
    args.insert(args.begin(), "glint-view");
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    return parseViewOptions(static_cast<int>(argv.size()), argv.data(), options);
}

int exitCodeOf(std::vector<std::string> args) {
    ViewOptions options;
    const auto code = parse(std::move(args), options);
    return code ? *code : -1;
}

} // namespace

TEST(ViewOptions, DefaultsAndScriptedOptions) {
    ViewOptions o;
    ASSERT_FALSE(parse({"--frames", "30", "--orbit", "--camera-fixed", "--screenshot", "a.png", "--size",
                        "320x180", "--pipeline", "forward", "--ssr", "hiz", "--present-mode", "mailbox"},
                       o));
    EXPECT_EQ(o.frames, 30u);
    EXPECT_TRUE(o.orbit);
    EXPECT_TRUE(o.cameraFixed);
    EXPECT_EQ(o.screenshot, "a.png");
    EXPECT_EQ(o.width, 320u);
    EXPECT_EQ(o.height, 180u);
    EXPECT_EQ(o.pipeline, passes::PipelineKind::Forward);
    EXPECT_EQ(o.ssr.tracer, passes::SsrTracer::HiZ);
    EXPECT_EQ(o.presentMode, VK_PRESENT_MODE_MAILBOX_KHR);
}

TEST(ViewOptions, UsageErrorsExitTwo) {
    EXPECT_EQ(exitCodeOf({"--size", "0x10"}), 2);
    EXPECT_EQ(exitCodeOf({"--size", "wide"}), 2);
    EXPECT_EQ(exitCodeOf({"--pipeline", "raytraced"}), 2);
    EXPECT_EQ(exitCodeOf({"--ssr", "off", "--view", "steps"}), 2);
    EXPECT_EQ(exitCodeOf({"--thickness", "-1"}), 2);
    EXPECT_EQ(exitCodeOf({"--present-mode", "vsync"}), 2);
    EXPECT_EQ(exitCodeOf({"--screenshot", "a.png"}), 2); // needs --frames
    EXPECT_EQ(exitCodeOf({"--camera-fixed"}), 2);        // needs --frames
    EXPECT_EQ(exitCodeOf({"--cycle"}), 2);               // needs --frames
    EXPECT_EQ(exitCodeOf({"--frames", "3", "--resize", "0x0"}), 2);
    EXPECT_EQ(exitCodeOf({"--frames", "3", "--screenshot-panel"}), 2); // needs --screenshot
    EXPECT_EQ(exitCodeOf({"--help"}), 0);
}

TEST(SwapchainChoice, PrefersEightBitSrgbAndNamesWhatIsOffered) {
    const VkColorSpaceKHR srgb = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    EXPECT_EQ(chooseSurfaceFormat({{VK_FORMAT_B8G8R8A8_UNORM, srgb}, {VK_FORMAT_B8G8R8A8_SRGB, srgb}}).format,
              VK_FORMAT_B8G8R8A8_SRGB);
    EXPECT_EQ(chooseSurfaceFormat({{VK_FORMAT_R8G8B8A8_SRGB, srgb}}).format, VK_FORMAT_R8G8B8A8_SRGB);
    try {
        chooseSurfaceFormat({{VK_FORMAT_B8G8R8A8_UNORM, srgb}});
        FAIL() << "a surface without an sRGB format must be rejected";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(VK_FORMAT_B8G8R8A8_UNORM)), std::string::npos);
    }
}

TEST(SwapchainChoice, PresentModeFallsBackToFifo) {
    EXPECT_EQ(choosePresentMode({VK_PRESENT_MODE_FIFO_KHR, VK_PRESENT_MODE_MAILBOX_KHR},
                                VK_PRESENT_MODE_MAILBOX_KHR),
              VK_PRESENT_MODE_MAILBOX_KHR);
    EXPECT_EQ(choosePresentMode({VK_PRESENT_MODE_FIFO_KHR}, VK_PRESENT_MODE_IMMEDIATE_KHR),
              VK_PRESENT_MODE_FIFO_KHR);
}

TEST(OrbitCamera, StartsAtTheSceneCameraAndTurnsAroundTheTarget) {
    scene::Camera start;
    start.position = {3.0f, 2.0f, 8.0f};
    start.target = {0.5f, 0.0f, -1.0f};
    OrbitCamera camera(start);
    EXPECT_LT(glm::length(camera.camera().position - start.position), 1e-4f);
    camera.orbit(6.2831853f);
    EXPECT_LT(glm::length(camera.camera().position - start.position), 1e-3f);
    const float distance = camera.distance();
    camera.update({0, 0, 1.0f, 0, 0, 0, 0}); // one wheel step closer
    EXPECT_LT(camera.distance(), distance);
    camera.update({0, 100000.0f, 0, 0, 0, 0, 0}); // dragging far up stops short of the pole
    EXPECT_LT(camera.pitch(), 1.5708f);
    camera.reset();
    EXPECT_LT(glm::length(camera.camera().position - start.position), 1e-4f);
}

TEST(OrbitCamera, FlyKeysMoveCameraAndTargetTogether) {
    scene::Camera start;
    OrbitCamera camera(start);
    const scene::Camera before = camera.camera();
    camera.update({0, 0, 0, 1.0f, 0, 0, 0.5f}); // W for half a second
    const scene::Camera after = camera.camera();
    const glm::vec3 moved = after.position - before.position;
    EXPECT_GT(glm::dot(moved, glm::normalize(before.target - before.position)), 0.0f);
    EXPECT_LT(glm::length((after.target - before.target) - moved), 1e-4f);
}

TEST(ScriptedRun, CycleChangesTheGraphAndComesBack) {
    PanelState start;
    PanelState s = start;
    applyCycleStep(s, start, 1);
    EXPECT_EQ(s.pipeline, passes::PipelineKind::Forward);
    applyCycleStep(s, start, 2);
    EXPECT_EQ(s.ssr.tracer, passes::SsrTracer::HiZ);
    applyCycleStep(s, start, 5, true);
    EXPECT_TRUE(s.savePng);
    applyCycleStep(s, start, 5, false);
    EXPECT_FALSE(s.savePng);
    applyCycleStep(s, start, 6);
    EXPECT_FALSE(s.ssrOn);
    applyCycleStep(s, start, 7);
    EXPECT_NE(s.aliasing, start.aliasing);
    applyCycleStep(s, start, 8);
    EXPECT_EQ(s.pipeline, start.pipeline);
    EXPECT_EQ(s.ssrOn, start.ssrOn);
    EXPECT_EQ(s.ssr.tracer, start.ssr.tracer);
    EXPECT_EQ(s.aliasing, start.aliasing);
}
