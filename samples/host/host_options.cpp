#include "host_options.h"

#include "command_line.h"
#include "number_parse.h"
#include "sample_options.h"

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <cstring>

namespace glint::host {
namespace {

struct RawOptions {
    std::string size = "1280x720", frames = "5", tracer = "linear-v2", camera, depth = "d32";
};

void convert(const RawOptions& raw, HostOptions& options) {
    using cli::UsageError;
    const cli::Size2 size = cli::parseSize("--size", raw.size, 1, samples::kMaxSampleSize);
    options.width = size.width;
    options.height = size.height;
    options.frames =
        static_cast<uint32_t>(cli::parseUnsigned("--frames", raw.frames, 1, samples::kMaxSampleFrames));
    const auto tracer = passes::parseTracer(raw.tracer);
    if (!tracer)
        throw UsageError("--ssr/--tracer",
                         "unknown tracer '" + raw.tracer + "' (linear-v0, linear-v1, linear-v2, hiz)");
    options.tracer = *tracer;
    if (raw.depth == "d32")
        options.depthFormat = VK_FORMAT_D32_SFLOAT;
    else if (raw.depth == "d24s8")
        options.depthFormat = VK_FORMAT_D24_UNORM_S8_UINT;
    else
        throw UsageError("--depth", "unknown depth format '" + raw.depth + "' (d32, d24s8)");
    if (!raw.camera.empty()) {
        options.camera = samples::parseCameraPlacement(raw.camera);
        if (!options.camera)
            throw UsageError("--camera",
                             "must be x,y,z:tx,ty,tz (six finite numbers, position != target), got '" +
                                 raw.camera + "'");
    }
    cli::requireWritableOutput("--out", options.out);
    // GLINT_VALIDATION=1 turns it on as for the other samples (the tests set it).
    if (const char* v = std::getenv("GLINT_VALIDATION"); v && std::strcmp(v, "1") == 0)
        options.validation = true;
}

} // namespace

std::optional<int> parseHostOptions(int argc, char** argv, HostOptions& options) {
    CLI::App app{
        "glint-host: a plain-Vulkan forward renderer that runs glint's Hi-Z + SSR + composite on its "
        "own images and command buffers, and writes a PNG"};
    app.footer(cli::exitCodesHelp() +
               "\nWith --validation, exit code 3 means the layer reported any warning or error.");
    RawOptions raw;
    app.add_option("--size", raw.size,
                   "output size WxH, 1.." + std::to_string(samples::kMaxSampleSize) + " each")
        ->capture_default_str();
    app.add_option("--frames", raw.frames,
                   "frames to render (2 in flight), 1.." + std::to_string(samples::kMaxSampleFrames))
        ->capture_default_str();
    app.add_option("--out", options.out, "output PNG")->capture_default_str();
    app.add_option("--ssr,--tracer", raw.tracer, "SSR tracer: linear-v0 | linear-v1 | linear-v2 | hiz")
        ->capture_default_str();
    app.add_option("--camera", raw.camera, "camera position and target: x,y,z:tx,ty,tz");
    app.add_option("--depth", raw.depth, "the host's depth buffer: d32 | d24s8")->capture_default_str();
    app.add_flag("--reversed-z", options.reversedZ,
                 "render reversed-Z depth (near 1, far 0, GREATER); SSR is told so");
    app.add_flag("--validation", options.validation,
                 "Khronos validation layer with synchronization validation (also GLINT_VALIDATION=1)");
    return cli::parseCommandLine(app, "glint-host", argc, argv, [&] { convert(raw, options); });
}

} // namespace glint::host
