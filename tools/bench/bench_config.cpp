#include "bench_config.h"

#include "command_line.h"
#include "number_parse.h"

#include <CLI/CLI.hpp>
#include <algorithm>

namespace glint::bench {
namespace {

struct RawOptions {
    std::string sizes = "1920x1080", tracers = "linear-v2", iterations = "2000", pipeline = "deferred";
    std::string workgroups = "8x16", hizStarts = "2", hizBuilds = "single", glossy = "off",
                variants = "default", warmup, frames;
};

constexpr uint64_t kMaxFrames = 100000;
constexpr int64_t kMaxIterations = 1000000;

void convert(const RawOptions& raw, BenchOptions& options) {
    using cli::UsageError;
    options.sizes.clear();
    for (const std::string& s : cli::splitList("--sizes", raw.sizes)) {
        const cli::Size2 size = cli::parseSize("--sizes", s, 4, 16384);
        options.sizes.push_back({size.width, size.height});
    }
    options.workgroups.clear();
    for (const std::string& s : cli::splitList("--workgroups", raw.workgroups)) {
        const cli::Size2 shape = cli::parseSize("--workgroups", s, 1, 1024);
        if (uint64_t(shape.width) * shape.height > 1024)
            throw UsageError("--workgroups", "'" + s + "' has more than 1024 threads");
        options.workgroups.push_back({shape.width, shape.height});
    }
    options.hizStartLevels.clear();
    for (const std::string& l : cli::splitList("--hiz-start", raw.hizStarts))
        options.hizStartLevels.push_back(static_cast<int>(cli::parseInteger("--hiz-start", l, 0, 15)));
    options.hizBuilds.clear();
    for (const std::string& b : cli::splitList("--hiz-build", raw.hizBuilds)) {
        if (b != "single" && b != "per-level")
            throw UsageError("--hiz-build", "unknown build '" + b + "' (single, per-level)");
        options.hizBuilds.push_back(b == "single" ? passes::HiZBuild::SingleDispatch
                                                  : passes::HiZBuild::PerLevel);
    }
    options.glossy.clear();
    for (const std::string& g : cli::splitList("--glossy", raw.glossy)) {
        if (g != "off" && g != "on")
            throw UsageError("--glossy", "unknown value '" + g + "' (off, on)");
        options.glossy.push_back(g == "on");
    }
    options.variants.clear();
    for (const std::string& v : cli::splitList("--ssr-variants", raw.variants))
        options.variants.push_back(parseSsrVariant(v));
    options.tracers.clear();
    for (const std::string& t : cli::splitList("--tracers", raw.tracers)) {
        if (t == "off")
            options.tracers.push_back(std::nullopt);
        else if (auto tracer = passes::parseTracer(t))
            options.tracers.push_back(*tracer);
        else
            throw UsageError("--tracers",
                             "unknown tracer '" + t + "' (off, linear-v0, linear-v1, linear-v2, hiz)");
    }
    options.iterations.clear();
    for (const std::string& i : cli::splitList("--iterations", raw.iterations))
        options.iterations.push_back(
            static_cast<int>(cli::parseInteger("--iterations", i, 1, kMaxIterations)));
    if (raw.pipeline != "deferred" && raw.pipeline != "forward")
        throw UsageError("--pipeline", "'" + raw.pipeline + "' is not deferred or forward");
    options.pipeline = raw.pipeline == "deferred" ? PipelineKind::Deferred : PipelineKind::Forward;
    options.warmup = static_cast<uint32_t>(cli::parseUnsigned("--warmup", raw.warmup, 0, kMaxFrames));
    options.frames = static_cast<uint32_t>(cli::parseUnsigned("--frames", raw.frames, 1, kMaxFrames));
    if (options.scene != "temple")
        cli::requireInputFile("--scene", options.scene);
    if (!options.environment.empty())
        cli::requireInputFile("--environment", options.environment);
    cli::requireWritableOutput("--json", options.json);
    cli::requireWritableOutput("--markdown", options.markdown);
}

bool onOff(const std::string& key, const std::string& value) {
    if (value != "on" && value != "off")
        throw cli::UsageError("--ssr-variants", key + "=" + value + ": expected on or off");
    return value == "on";
}

} // namespace

void SsrVariant::applyTo(passes::SsrSettings& s) const {
    if (classifyTiles)
        s.classifyTiles = *classifyTiles;
    if (minTraceOccupancy)
        s.minTraceOccupancy = *minTraceOccupancy;
    if (linearBatch)
        s.linearBatch = *linearBatch;
    if (halfResolution)
        s.halfResolution = *halfResolution;
    if (crossingTest)
        s.crossingTest = *crossingTest;
    if (depthPlaneTest)
        s.depthPlaneTest = *depthPlaneTest;
    if (rejectBackFaces)
        s.rejectBackFaces = *rejectBackFaces;
    if (traceTowardCamera)
        s.traceTowardCamera = *traceTowardCamera;
    if (refineHits)
        s.refineHits = *refineHits;
    if (thicknessMode) {
        s.thicknessMode = *thicknessMode;
        s.maxThickness = *thicknessMode == passes::SsrThickness::ClipSpace ? 0.001f : 0.03f;
    }
}

SsrVariant parseSsrVariant(const std::string& text) {
    SsrVariant v;
    v.label = text;
    if (text == "default")
        return v;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find('+', begin), text.size());
        const std::string change = text.substr(begin, end - begin);
        const std::size_t eq = change.find('=');
        if (eq == std::string::npos)
            throw cli::UsageError("--ssr-variants",
                                  "'" + change +
                                      "' is not key=value (tiles=on|off, exit=K, batch=2|4, "
                                      "half=on|off, crossing/plane/backfaces/toward/refine=on|off, "
                                      "thickness=view|clip) or 'default'");
        const std::string key = change.substr(0, eq), value = change.substr(eq + 1);
        if (key == "tiles")
            v.classifyTiles = onOff(key, value);
        else if (key == "half")
            v.halfResolution = onOff(key, value);
        else if (key == "crossing")
            v.crossingTest = onOff(key, value);
        else if (key == "plane")
            v.depthPlaneTest = onOff(key, value);
        else if (key == "backfaces")
            v.rejectBackFaces = onOff(key, value);
        else if (key == "toward")
            v.traceTowardCamera = onOff(key, value);
        else if (key == "refine")
            v.refineHits = onOff(key, value);
        else if (key == "thickness") {
            if (value != "view" && value != "clip")
                throw cli::UsageError("--ssr-variants", "thickness=" + value + ": expected view or clip");
            v.thicknessMode =
                value == "clip" ? passes::SsrThickness::ClipSpace : passes::SsrThickness::ViewSpace;
        } else if (key == "exit")
            v.minTraceOccupancy = static_cast<uint32_t>(cli::parseUnsigned("--ssr-variants", value, 0, 128));
        else if (key == "batch") {
            v.linearBatch = static_cast<uint32_t>(cli::parseUnsigned("--ssr-variants", value, 2, 4));
            if (*v.linearBatch == 3)
                throw cli::UsageError("--ssr-variants", "batch=3: the batch is 2 or 4");
        } else
            throw cli::UsageError("--ssr-variants", "unknown key '" + key +
                                                        "' (tiles, exit, batch, half, crossing, plane, "
                                                        "backfaces, toward, refine, thickness)");
        begin = end + 1;
    }
    return v;
}

const char* pipelineName(PipelineKind kind) {
    return kind == PipelineKind::Deferred ? "deferred" : "forward";
}

std::optional<int> parseBenchOptions(int argc, char** argv, BenchOptions& options) {
    CLI::App app{"glint-bench: GPU time per pass for SSR configurations (median and spread over N frames)"};
    app.footer(cli::exitCodesHelp());
    RawOptions raw;
    raw.warmup = std::to_string(options.warmup);
    raw.frames = std::to_string(options.frames);
    app.add_option("--sizes", raw.sizes, "comma-separated WxH list (4..16384 each)")->capture_default_str();
    app.add_option("--tracers", raw.tracers, "comma-separated: off, linear-v0, linear-v1, linear-v2, hiz")
        ->capture_default_str();
    app.add_option("--iterations", raw.iterations,
                   "comma-separated SSR iteration caps (1.." + std::to_string(kMaxIterations) + ")")
        ->capture_default_str();
    app.add_option("--pipeline", raw.pipeline, "deferred | forward")->capture_default_str();
    app.add_option("--workgroups", raw.workgroups,
                   "comma-separated SSR workgroup shapes WxH (1..1024 threads)")
        ->capture_default_str();
    app.add_option("--hiz-start", raw.hizStarts, "comma-separated Hi-Z start levels (0..15)")
        ->capture_default_str();
    app.add_option("--hiz-build", raw.hizBuilds, "comma-separated Hi-Z pyramid builds: single, per-level")
        ->capture_default_str();
    app.add_option("--glossy", raw.glossy,
                   "comma-separated: off, on (glossy SSR: GGX rays, temporal accumulation, denoise; timed "
                   "as the glossy chain next to the mirror-only trace)");
    app.add_option(
           "--ssr-variants", raw.variants,
           "comma-separated SSR performance variants over the defaults: 'default' or key=value changes "
           "joined by '+' (tiles=on|off, exit=K lanes, batch=2|4, half=on|off; issue #10's "
           "tests and guards: crossing, plane, backfaces, toward, refine=on|off, thickness=view|clip), e.g. "
           "default,tiles=off,exit=16,batch=2+tiles=off")
        ->capture_default_str();
    app.add_flag("--ceiling", options.ceiling,
                 "measure the device's peak ray-fetch rate and bandwidth first and report tracers and the "
                 "pyramid as fractions of them");
    app.add_option("--scene", options.scene, "'temple' or a .gltf/.glb file")->capture_default_str();
    app.add_option("--environment", options.environment,
                   "a Radiance .hdr equirect environment map (default: the procedural sky)");
    app.add_option("--warmup", raw.warmup, "frames rendered before measuring (0..100000)")
        ->capture_default_str();
    app.add_option("--frames", raw.frames, "measured frames per configuration (1..100000)")
        ->capture_default_str();
    app.add_option("--json", options.json, "write results as JSON");
    app.add_option("--markdown", options.markdown, "write the results table as Markdown");
    app.add_option("--device", options.device, "Vulkan device name substring");
    bool noSteps = false;
    app.add_flag("--no-steps", noSteps, "skip the instrumented frame that counts trace steps");
    return cli::parseCommandLine(app, "glint-bench", argc, argv, [&] {
        convert(raw, options);
        options.countSteps = !noSteps;
    });
}

} // namespace glint::bench
