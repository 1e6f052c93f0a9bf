#include "view_options.h"

#include "exit_codes.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <regex>

namespace glint::view {

const char* pipelineName(passes::PipelineKind pipeline) {
    return pipeline == passes::PipelineKind::Deferred ? "deferred" : "forward";
}

namespace {

int usageError(const std::string& text) {
    std::fprintf(stderr, "glint-view: %s\n", text.c_str());
    return cli::kExitUsage;
}

std::optional<VkPresentModeKHR> parsePresentMode(const std::string& name) {
    if (name == "fifo")
        return VK_PRESENT_MODE_FIFO_KHR;
    if (name == "mailbox")
        return VK_PRESENT_MODE_MAILBOX_KHR;
    if (name == "immediate")
        return VK_PRESENT_MODE_IMMEDIATE_KHR;
    return std::nullopt;
}

bool parseSize(const std::string& text, uint32_t& width, uint32_t& height) {
    const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, pattern) || std::stoul(m[1]) == 0 || std::stoul(m[2]) == 0 ||
        std::stoul(m[1]) > 16384 || std::stoul(m[2]) > 16384)
        return false;
    width = static_cast<uint32_t>(std::stoul(m[1]));
    height = static_cast<uint32_t>(std::stoul(m[2]));
    return true;
}

} // namespace

std::optional<int> parseViewOptions(int argc, char** argv, ViewOptions& options) {
    CLI::App app{"glint-view: the deferred and forward pipelines with SSR in a window"};
    std::string size = "1280x720", pipeline = "deferred", ssr = "linear-v2", view = "final", present = "fifo";
    app.add_option("--environment", options.environment,
                   "a Radiance .hdr equirect environment map (default: the procedural sky)");
    app.add_option("--scene", options.scene, "'temple' (built in) or a .gltf/.glb file")
        ->capture_default_str();
    app.add_option("--size", size, "window size WxH")->capture_default_str();
    app.add_option("--pipeline", pipeline, "deferred | forward")->capture_default_str();
    app.add_option("--ssr", ssr, "off | linear-v0 | linear-v1 | linear-v2 | hiz")->capture_default_str();
    app.add_option("--view", view, "final | reflection | hitmask | steps")->capture_default_str();
    app.add_option("--present-mode", present,
                   "fifo | mailbox | immediate (falls back to fifo when the surface lacks it)")
        ->capture_default_str();
    app.add_option("--device", options.device, "use the Vulkan device whose name contains this");
    app.add_flag("--no-aliasing", options.noAliasing, "start with transient aliasing off");
    app.add_flag(
        "--no-panel", [&](std::int64_t) { options.panel = false; }, "start with the panel hidden");
    app.add_option("--frames", options.frames, "present this many frames, then exit (0: until closed)")
        ->capture_default_str()
        ->check(CLI::Range(0u, 1000000u));
    app.add_flag("--orbit", options.orbit, "the camera circles the target on its own");
    app.add_flag("--camera-fixed", options.cameraFixed,
                 "the last frame uses the scene's own camera, as glint-deferred renders it");
    app.add_option("--screenshot", options.screenshot,
                   "PNG of the last frame, panel hidden (needs --frames)");
    app.add_flag("--screenshot-panel", options.screenshotPanel, "keep the panel in the --screenshot");
    std::string resize;
    app.add_flag("--cycle", options.cycle,
                 "every few frames switch pipeline, tracer, debug view or aliasing (needs --frames)");
    app.add_option("--resize", resize, "halfway through --frames, resize the window to WxH");
    app.add_option("--png-path", options.pngPath, "where the panel's 'save PNG' button writes")
        ->capture_default_str();
    app.add_option("--dot-path", options.dotPath, "where the panel's 'save DOT' button writes")
        ->capture_default_str();
    app.add_option("--dot", options.dot, "write the last frame's compiled graph as Graphviz DOT");
    app.add_option("--max-iterations", options.ssr.maxIterations, "SSR iteration cap")->capture_default_str();
    app.add_option("--thickness", options.ssr.maxThickness, "SSR hit thickness (view-space units by default)")
        ->capture_default_str();
    app.add_option("--edge-fade", options.ssr.edgeFade, "fade reflections near the screen border")
        ->capture_default_str();
    app.add_option("--reflective-metallic", options.reflectiveMetallic,
                   "glTF: materials at least this metallic are reflective")
        ->capture_default_str();
    app.add_option("--reflective-roughness", options.reflectiveRoughness,
                   "glTF: materials at most this rough are reflective")
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    if (!parseSize(size, options.width, options.height))
        return usageError("--size must be WxH with 1..16384 each, got '" + size + "'");
    if (!resize.empty() && !parseSize(resize, options.resizeWidth, options.resizeHeight))
        return usageError("--resize must be WxH with 1..16384 each, got '" + resize + "'");
    if ((options.cycle || !resize.empty()) && options.frames == 0)
        return usageError("--cycle and --resize need --frames N");

    if (pipeline == "deferred")
        options.pipeline = passes::PipelineKind::Deferred;
    else if (pipeline == "forward")
        options.pipeline = passes::PipelineKind::Forward;
    else
        return usageError("unknown --pipeline '" + pipeline + "' (deferred, forward)");

    if (ssr == "off")
        options.ssrOn = false;
    else if (auto tracer = passes::parseTracer(ssr))
        options.ssr.tracer = *tracer;
    else
        return usageError("unknown --ssr '" + ssr + "' (off, linear-v0, linear-v1, linear-v2, hiz)");
    if (auto v = passes::parseView(view))
        options.ssr.view = *v;
    else
        return usageError("unknown --view '" + view + "' (final, reflection, hitmask, steps)");
    if (!options.ssrOn && options.ssr.view != passes::SsrView::Final)
        return usageError("--view " + view + " needs SSR on");
    try {
        passes::validateSettings(options.ssr);
    } catch (const std::exception& e) {
        return usageError(e.what());
    }

    if (auto mode = parsePresentMode(present))
        options.presentMode = *mode;
    else
        return usageError("unknown --present-mode '" + present + "' (fifo, mailbox, immediate)");
    if (!options.screenshot.empty() && options.frames == 0)
        return usageError("--screenshot needs --frames N (the shot is of the last frame)");
    if (options.screenshotPanel && options.screenshot.empty())
        return usageError("--screenshot-panel needs --screenshot");
    if (options.cameraFixed && options.frames == 0)
        return usageError("--camera-fixed needs --frames N (it fixes the last frame's camera)");
    std::error_code error;
    if (!options.environment.empty() && !std::filesystem::is_regular_file(options.environment, error))
        return usageError("--environment: '" + options.environment + "' is not an existing regular file");
    return std::nullopt;
}

} // namespace glint::view
