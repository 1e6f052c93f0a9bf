#include "sample_options.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <regex>

namespace glint::samples {

std::optional<int> parseOptions(int argc, char** argv, const std::string& program, SampleOptions& options) {
    CLI::App app{program + ": renders a scene through glint's render graph to a PNG"};
    std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
    app.add_option("--scene", options.scene, "'temple' (built in) or a .gltf/.glb file")
        ->capture_default_str();
    app.add_option("--size", size, "output size WxH")->capture_default_str();
    app.add_option("--out", options.out, "output PNG")->capture_default_str();
    app.add_option("--dot", options.dot, "write the compiled graph as Graphviz DOT");
    app.add_option("--json", options.json, "write the compiled graph as JSON");
    app.add_option("--frames", options.frames, "frames to render (timings are of the last)")
        ->capture_default_str()
        ->check(CLI::Range(1u, 100000u));
    app.add_option("--device", options.device, "use the Vulkan device whose name contains this");
    app.add_flag("--no-aliasing", options.noAliasing,
                 "give every transient resource its own memory (debugging)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    const std::regex pattern(R"((\d+)x(\d+))");
    std::smatch m;
    if (!std::regex_match(size, m, pattern) || std::stoul(m[1]) == 0 || std::stoul(m[2]) == 0 ||
        std::stoul(m[1]) > 16384 || std::stoul(m[2]) > 16384) {
        std::fprintf(stderr, "%s: --size must be WxH with 1..16384 each, got '%s'\n", program.c_str(),
                     size.c_str());
        return 2;
    }
    options.width = static_cast<uint32_t>(std::stoul(m[1]));
    options.height = static_cast<uint32_t>(std::stoul(m[2]));
    return std::nullopt;
}

} // namespace glint::samples
