#include "view_options.h"

#include "command_line.h"
#include "exit_codes.h"
#include "number_parse.h"

#include <CLI/CLI.hpp>
#include <string>

namespace glint::view {

const char* pipelineName(passes::PipelineKind pipeline) {
    return pipeline == passes::PipelineKind::Deferred ? "deferred" : "forward";
}

namespace {

using cli::UsageError;

// The samples' limits (samples/common/sample_options.h), which glint-view does not link.
constexpr uint32_t kMaxWindowSide = 16384;
constexpr uint64_t kMaxFrames = 1000000;
constexpr int64_t kMaxSsrIterations = 1000000;

std::optional<VkPresentModeKHR> parsePresentMode(const std::string& name) {
    if (name == "fifo")
        return VK_PRESENT_MODE_FIFO_KHR;
    if (name == "mailbox")
        return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate")
        return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return std::nullopt;
}

// What CLI11 reads as text; converted and checked by convert().
struct RawViewOptions {
    std::string size = "1280x720", pipeline = "deferred", ssr = "linear-v2", view = "final", present = "fifo";
    std::string frames = "0", resize, maxIterations, thickness, edgeFade, metallic, roughness;
};

void convert(const RawViewOptions& raw, ViewOptions& options) {
    const cli::Size2 size = cli::parseSize("--size", raw.size, 1, kMaxWindowSide);
    options.width = size.width;
    options.height = size.height;
    options.frames = static_cast<uint32_t>(cli::parseUnsigned("--frames", raw.frames, 0, kMaxFrames));
    if (!raw.resize.empty()) {
        const cli::Size2 resize = cli::parseSize("--resize", raw.resize, 1, kMaxWindowSide);
        options.resizeWidth = resize.width;
        options.resizeHeight = resize.height;
    }
    if ((options.cycle || !raw.resize.empty()) && options.frames == 0)
        throw UsageError(options.cycle ? "--cycle" : "--resize", "needs --frames N");

    if (raw.pipeline == "deferred")
        options.pipeline = passes::PipelineKind::Deferred;
    else if (raw.pipeline == "forward")
        options.pipeline = passes::PipelineKind::Forward;
    else
        throw UsageError("--pipeline", "unknown pipeline '" + raw.pipeline + "' (deferred, forward)");

    if (raw.ssr == "off")
        options.ssrOn = false;
    else if (auto tracer = passes::parseTracer(raw.ssr))
        options.ssr.tracer = *tracer;
    else
        throw UsageError("--ssr",
                         "unknown tracer '" + raw.ssr + "' (off, linear-v0, linear-v1, linear-v2, hiz)");
    if (auto v = passes::parseView(raw.view))
        options.ssr.view = *v;
    else
        throw UsageError("--view", "unknown view '" + raw.view + "' (final, reflection, hitmask, steps)");
    if (!options.ssrOn && options.ssr.view != passes::SsrView::Final)
        throw UsageError("--view", raw.view + " needs SSR on");
    if (!raw.maxIterations.empty())
        options.ssr.maxIterations =
            static_cast<int>(cli::parseInteger("--max-iterations", raw.maxIterations, 1, kMaxSsrIterations));
    if (!raw.thickness.empty())
        options.ssr.maxThickness =
            static_cast<float>(cli::parseReal("--thickness", raw.thickness, {0.0, 1.0, true}));
    if (!raw.edgeFade.empty())
        options.ssr.edgeFade = static_cast<float>(cli::parseReal("--edge-fade", raw.edgeFade, {0.0, 0.5}));
    if (!raw.metallic.empty())
        options.reflectiveMetallic =
            static_cast<float>(cli::parseReal("--reflective-metallic", raw.metallic, {0.0, 1.0}));
    if (!raw.roughness.empty())
        options.reflectiveRoughness =
            static_cast<float>(cli::parseReal("--reflective-roughness", raw.roughness, {0.0, 1.0}));
    try {
        passes::validateSettings(options.ssr);
    } catch (const std::exception& e) {
        throw UsageError("SSR settings", e.what());
    }

    if (auto mode = parsePresentMode(raw.present))
        options.presentMode = *mode;
    else
        throw UsageError("--present-mode", "unknown mode '" + raw.present + "' (fifo, mailbox, immediate)");
    if (!options.screenshot.empty() && options.frames == 0)
        throw UsageError("--screenshot", "needs --frames N (the shot is of the last frame)");
    if (options.screenshotPanel && options.screenshot.empty())
        throw UsageError("--screenshot-panel", "needs --screenshot");
    if (options.cameraFixed && options.frames == 0)
        throw UsageError("--camera-fixed", "needs --frames N (it fixes the last frame's camera)");

    if (options.scene != "temple")
        cli::requireInputFile("--scene", options.scene);
    if (!options.environment.empty())
        cli::requireInputFile("--environment", options.environment);
    cli::requireWritableOutput("--screenshot", options.screenshot);
    cli::requireWritableOutput("--dot", options.dot);
}

} // namespace

std::optional<int> parseViewOptions(int argc, char** argv, ViewOptions& options) {
    CLI::App app{"glint-view: the deferred and forward pipelines with SSR in a window"};
    RawViewOptions raw;
    app.add_option("--environment", options.environment,
                   "a Radiance .hdr equirect environment map (default: the procedural sky)");
    app.add_option("--scene", options.scene, "'temple' (built in) or a .gltf/.glb file")
        ->capture_default_str();
    app.add_option("--size", raw.size, "window size WxH, 1.." + std::to_string(kMaxWindowSide) + " each")
        ->capture_default_str();
    app.add_option("--pipeline", raw.pipeline, "deferred | forward")->capture_default_str();
    app.add_option("--ssr", raw.ssr, "off | linear-v0 | linear-v1 | linear-v2 | hiz")->capture_default_str();
    app.add_option("--view", raw.view, "final | reflection | hitmask | steps")->capture_default_str();
    app.add_option("--present-mode", raw.present,
                   "fifo | mailbox | immediate (falls back to fifo when the surface lacks it)")
        ->capture_default_str();
    app.add_option("--device", options.device, "use the Vulkan device whose name contains this");
    app.add_flag("--no-aliasing", options.noAliasing, "start with transient aliasing off");
    app.add_flag(
        "--no-panel", [&](std::int64_t) { options.panel = false; }, "start with the panel hidden");
    app.add_option("--frames", raw.frames,
                   "present this many frames, then exit (0: until closed; up to " +
                       std::to_string(kMaxFrames) + ")")
        ->capture_default_str();
    app.add_flag("--orbit", options.orbit, "the camera circles the target on its own");
    app.add_flag("--camera-fixed", options.cameraFixed,
                 "the last frame uses the scene's own camera, as glint-deferred renders it");
    app.add_option("--screenshot", options.screenshot,
                   "PNG of the last frame, panel hidden (needs --frames)");
    app.add_flag("--screenshot-panel", options.screenshotPanel, "keep the panel in the --screenshot");
    app.add_flag("--cycle", options.cycle,
                 "every few frames switch pipeline, tracer, debug view or aliasing (needs --frames)");
    app.add_option("--resize", raw.resize, "halfway through --frames, resize the window to WxH");
    app.add_option("--png-path", options.pngPath, "where the panel's 'save PNG' button writes")
        ->capture_default_str();
    app.add_option("--dot-path", options.dotPath, "where the panel's 'save DOT' button writes")
        ->capture_default_str();
    app.add_option("--dot", options.dot, "write the last frame's compiled graph as Graphviz DOT");
    app.add_option("--max-iterations", raw.maxIterations,
                   "SSR iteration cap, 1.." + std::to_string(kMaxSsrIterations) + " (default " +
                       std::to_string(options.ssr.maxIterations) + ")");
    app.add_option("--thickness", raw.thickness, "SSR hit thickness, (0, 1] (view-space units by default)");
    app.add_option("--edge-fade", raw.edgeFade, "fade reflections near the screen border (fraction, 0..0.5)");
    app.add_option("--reflective-metallic", raw.metallic,
                   "glTF: materials at least this metallic are reflective (0..1, default 0.5)");
    app.add_option("--reflective-roughness", raw.roughness,
                   "glTF: materials at most this rough are reflective (0..1, default 0.35)");
    app.footer(cli::exitCodesHelp(
        "runtime or scene error, or no display (glint-deferred and glint-forward need none)"));
    return cli::parseCommandLine(app, "glint-view", argc, argv, [&] { convert(raw, options); });
}

} // namespace glint::view
