#include "bench_config.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <regex>
#include <sstream>

namespace glint::bench {
namespace {

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty())
            out.push_back(item);
    return out;
}

} // namespace

const char* pipelineName(PipelineKind kind) {
    return kind == PipelineKind::Deferred ? "deferred" : "forward";
}

std::optional<int> parseBenchOptions(int argc, char** argv, BenchOptions& options) {
    CLI::App app{"glint-bench: GPU time per pass for SSR configurations (median and spread over N frames)"};
    std::string sizes = "1920x1080", tracers = "linear-v2", iterations = "2000", pipeline = "deferred";
    app.add_option("--sizes", sizes, "comma-separated WxH list")->capture_default_str();
    app.add_option("--tracers", tracers, "comma-separated: off, linear-v0, linear-v1, linear-v2, hiz")
        ->capture_default_str();
    app.add_option("--iterations", iterations, "comma-separated SSR iteration caps")->capture_default_str();
    app.add_option("--pipeline", pipeline, "deferred | forward")->capture_default_str();
    std::string workgroups = "8x16", hizStarts = "2";
    app.add_option("--workgroups", workgroups, "comma-separated SSR workgroup shapes WxH")
        ->capture_default_str();
    app.add_option("--hiz-start", hizStarts, "comma-separated Hi-Z start levels")->capture_default_str();
    app.add_option("--scene", options.scene, "'temple' or a .gltf/.glb file")->capture_default_str();
    app.add_option("--warmup", options.warmup, "frames rendered before measuring")->capture_default_str();
    app.add_option("--frames", options.frames, "measured frames per configuration")
        ->capture_default_str()
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--json", options.json, "write results as JSON");
    app.add_option("--markdown", options.markdown, "write the results table as Markdown");
    app.add_option("--device", options.device, "Vulkan device name substring");
    bool noSteps = false;
    app.add_flag("--no-steps", noSteps, "skip the instrumented frame that counts trace steps");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    options.countSteps = !noSteps;
    options.sizes.clear();
    const std::regex pattern(R"((\d+)x(\d+))");
    for (const std::string& s : split(sizes)) {
        std::smatch m;
        if (!std::regex_match(s, m, pattern) || std::stoul(m[1]) < 4 || std::stoul(m[2]) < 4) {
            std::fprintf(stderr, "glint-bench: bad size '%s' (WxH, at least 4x4)\n", s.c_str());
            return 2;
        }
        options.sizes.push_back({uint32_t(std::stoul(m[1])), uint32_t(std::stoul(m[2]))});
    }
    options.workgroups.clear();
    for (const std::string& s : split(workgroups)) {
        std::smatch m;
        if (!std::regex_match(s, m, pattern) || std::stoul(m[1]) * std::stoul(m[2]) == 0 ||
            std::stoul(m[1]) * std::stoul(m[2]) > 1024) {
            std::fprintf(stderr, "glint-bench: bad workgroup '%s' (WxH, 1..1024 threads)\n", s.c_str());
            return 2;
        }
        options.workgroups.push_back({uint32_t(std::stoul(m[1])), uint32_t(std::stoul(m[2]))});
    }
    options.hizStartLevels.clear();
    for (const std::string& l : split(hizStarts)) {
        try {
            const int level = std::stoi(l);
            if (level < 0 || level > 15)
                throw std::invalid_argument(l);
            options.hizStartLevels.push_back(level);
        } catch (const std::exception&) {
            std::fprintf(stderr, "glint-bench: bad Hi-Z start level '%s'\n", l.c_str());
            return 2;
        }
    }
    options.tracers.clear();
    for (const std::string& t : split(tracers)) {
        if (t == "off") {
            options.tracers.push_back(std::nullopt);
        } else if (auto tracer = passes::parseTracer(t)) {
            options.tracers.push_back(*tracer);
        } else {
            std::fprintf(stderr, "glint-bench: unknown tracer '%s'\n", t.c_str());
            return 2;
        }
    }
    options.iterations.clear();
    for (const std::string& i : split(iterations)) {
        try {
            const int value = std::stoi(i);
            if (value < 1)
                throw std::invalid_argument(i);
            options.iterations.push_back(value);
        } catch (const std::exception&) {
            std::fprintf(stderr, "glint-bench: bad iteration cap '%s'\n", i.c_str());
            return 2;
        }
    }
    if (pipeline != "deferred" && pipeline != "forward") {
        std::fprintf(stderr, "glint-bench: --pipeline must be deferred or forward\n");
        return 2;
    }
    options.pipeline = pipeline == "deferred" ? PipelineKind::Deferred : PipelineKind::Forward;
    if (options.sizes.empty() || options.tracers.empty() || options.iterations.empty() ||
        options.workgroups.empty() || options.hizStartLevels.empty()) {
        std::fprintf(stderr, "glint-bench: --sizes, --tracers and --iterations need at least one value\n");
        return 2;
    }
    return std::nullopt;
}

} // namespace glint::bench
