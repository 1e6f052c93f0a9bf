#include "sample_options.h"

#include "command_line.h"
#include "number_parse.h"

#include <CLI/CLI.hpp>
#include <cstdio>

namespace glint::samples {
namespace {

// Numeric options are read as text and converted by the shared parser (cli::parse*),
// so every range, NaN and overflow check lives in one place.
struct RawOptions {
    std::string size, frames, maxIterations, thickness, edgeFade, metallic, roughness;
    std::string ssr = "linear-v2", view = "final";
    std::string camera;
    std::string cameraPath = "static";
    bool glossy = false;
    bool halfResolution = false;
};

std::string realText(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%g", value);
    return buffer;
}

void convert(const RawOptions& raw, SampleOptions& options) {
    using cli::UsageError;
    const cli::Size2 size = cli::parseSize("--size", raw.size, 1, kMaxSampleSize);
    options.width = size.width;
    options.height = size.height;
    options.frames = static_cast<uint32_t>(cli::parseUnsigned("--frames", raw.frames, 1, kMaxSampleFrames));
    options.reflectiveMetallic =
        static_cast<float>(cli::parseReal("--reflective-metallic", raw.metallic, {0.0, 1.0}));
    options.reflectiveRoughness =
        static_cast<float>(cli::parseReal("--reflective-roughness", raw.roughness, {0.0, 1.0}));

    passes::SsrSettings ssr;
    ssr.maxIterations =
        static_cast<int>(cli::parseInteger("--max-iterations", raw.maxIterations, 1, kMaxSsrIterations));
    ssr.maxThickness = static_cast<float>(cli::parseReal("--thickness", raw.thickness, {0.0, 1.0, true}));
    ssr.edgeFade = static_cast<float>(cli::parseReal("--edge-fade", raw.edgeFade, {0.0, 0.5}));
    if (raw.ssr == "off") {
        options.ssr.reset();
    } else if (auto tracer = passes::parseTracer(raw.ssr)) {
        ssr.tracer = *tracer;
        ssr.glossy.enabled = raw.glossy;
        ssr.halfResolution = raw.halfResolution;
        options.ssr = ssr;
    } else {
        throw UsageError("--ssr",
                         "unknown tracer '" + raw.ssr + "' (off, linear-v0, linear-v1, linear-v2, hiz)");
    }
    const auto view = passes::parseView(raw.view);
    if (!view)
        throw UsageError("--view", "unknown view '" + raw.view +
                                       "' (final, reflection, hitmask, steps, raw, accumulated, confidence, "
                                       "denoised)");
    if (options.ssr)
        options.ssr->view = *view;
    else if (*view != passes::SsrView::Final)
        throw UsageError("--view", raw.view + " needs SSR on");
    if (options.ssr && options.ssr->glossyView() && !raw.glossy)
        throw UsageError("--view", raw.view + " needs --glossy");
    if (raw.glossy && !options.ssr)
        throw UsageError("--glossy", "needs SSR on");
    if (raw.halfResolution && !options.ssr)
        throw UsageError("--half-resolution", "needs SSR on");
    const auto path = parseCameraPath(raw.cameraPath);
    if (!path)
        throw UsageError("--camera-path", "unknown path '" + raw.cameraPath + "' (static, orbit)");
    options.cameraPath = *path;
    if (options.compare && !options.ssr)
        throw UsageError("--compare", "needs SSR on");

    if (!raw.camera.empty()) {
        options.camera = parseCameraPlacement(raw.camera);
        if (!options.camera)
            throw UsageError("--camera",
                             "must be x,y,z:tx,ty,tz (six finite numbers, position != target), got '" +
                                 raw.camera + "'");
    }
    if (options.scene != "temple")
        cli::requireInputFile("--scene", options.scene);
    if (!options.environment.empty())
        cli::requireInputFile("--environment", options.environment);
    cli::requireWritableOutput("--out", options.out);
    cli::requireWritableOutput("--dot", options.dot);
    cli::requireWritableOutput("--json", options.json);
}

} // namespace

std::optional<int> parseOptions(int argc, char** argv, const std::string& program, SampleOptions& options) {
    CLI::App app{program + ": renders a scene through glint's render graph to a PNG"};
    app.footer(cli::exitCodesHelp());
    const passes::SsrSettings defaults;
    RawOptions raw;
    raw.size = std::to_string(options.width) + "x" + std::to_string(options.height);
    raw.frames = std::to_string(options.frames);
    raw.maxIterations = std::to_string(defaults.maxIterations);
    raw.thickness = realText(defaults.maxThickness);
    raw.edgeFade = realText(defaults.edgeFade);
    raw.metallic = realText(options.reflectiveMetallic);
    raw.roughness = realText(options.reflectiveRoughness);

    app.add_option("--scene", options.scene, "'temple' (built in) or a .gltf/.glb file")
        ->capture_default_str();
    app.add_option("--size", raw.size, "output size WxH, 1.." + std::to_string(kMaxSampleSize) + " each")
        ->capture_default_str();
    app.add_option("--out", options.out, "output PNG")->capture_default_str();
    app.add_option("--dot", options.dot, "write the compiled graph as Graphviz DOT");
    app.add_option("--json", options.json, "write the compiled graph as JSON");
    app.add_option("--frames", raw.frames,
                   "frames to render, 1.." + std::to_string(kMaxSampleFrames) + " (timings are of the last)")
        ->capture_default_str();
    app.add_option("--device", options.device, "use the Vulkan device whose name contains this");
    app.add_flag("--no-aliasing", options.noAliasing,
                 "give every transient resource its own memory (debugging)");
    app.add_option("--reflective-metallic", raw.metallic,
                   "glTF: materials at least this metallic (0..1) are reflective (mask 1)")
        ->capture_default_str();
    app.add_option("--reflective-roughness", raw.roughness,
                   "glTF: materials at most this rough (0..1) are reflective (mask 1)")
        ->capture_default_str();
    app.add_option("--camera", raw.camera, "camera position and target: x,y,z:tx,ty,tz");
    app.add_option("--environment", options.environment,
                   "a Radiance .hdr equirect environment map (default: the procedural sky)");
    app.add_option("--ssr", raw.ssr, "off | linear-v0 | linear-v1 | linear-v2 | hiz")->capture_default_str();
    app.add_option(
           "--view", raw.view,
           "final | reflection | hitmask | steps; with --glossy also raw | accumulated | confidence | "
           "denoised")
        ->capture_default_str();
    app.add_flag("--glossy", raw.glossy,
                 "glossy SSR: GGX-sampled rays on rough pixels, temporal accumulation, spatial denoise");
    app.add_flag(
        "--half-resolution", raw.halfResolution,
        "SSR traces one ray per 2x2 pixels, upsampled depth- and normal-aware (glossy pixels are then "
        "accumulated at full resolution)");
    app.add_option("--camera-path", raw.cameraPath,
                   "static | orbit (the camera circles its target, 0.5 degrees per frame)")
        ->capture_default_str();
    app.add_flag("--compare", options.compare, "write SSR on (left) and off (right) side by side");
    app.add_option("--max-iterations", raw.maxIterations,
                   "SSR iteration cap, 1.." + std::to_string(kMaxSsrIterations))
        ->capture_default_str();
    app.add_option("--thickness", raw.thickness,
                   "SSR hit thickness, (0, 1]: view-space units at 1 unit away, growing with distance")
        ->capture_default_str();
    app.add_option("--edge-fade", raw.edgeFade, "fade reflections near the screen border (fraction, 0..0.5)")
        ->capture_default_str();
    return cli::parseCommandLine(app, program, argc, argv, [&] { convert(raw, options); });
}

} // namespace glint::samples
