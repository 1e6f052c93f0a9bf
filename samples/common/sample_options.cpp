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
    app.add_option("--reflective-metallic", options.reflectiveMetallic,
                   "glTF: materials at least this metallic are reflective (mask 1)")
        ->capture_default_str();
    app.add_option("--reflective-roughness", options.reflectiveRoughness,
                   "glTF: materials at most this rough are reflective (mask 1)")
        ->capture_default_str();
    std::string ssr = "linear-v2", view = "final";
    std::string camera;
    app.add_option("--camera", camera, "camera position and target: x,y,z:tx,ty,tz");

    passes::SsrSettings ssrSettings;
    app.add_option("--ssr", ssr, "off | linear-v0 | linear-v1 | linear-v2 | hiz")->capture_default_str();
    app.add_option("--view", view, "final | reflection | hitmask | steps")->capture_default_str();
    app.add_flag("--compare", options.compare, "write SSR on (left) and off (right) side by side");
    app.add_option("--max-iterations", ssrSettings.maxIterations, "SSR iteration cap")->capture_default_str();
    app.add_option("--thickness", ssrSettings.maxThickness,
                   "SSR hit thickness (view-space units at 1 unit away, growing with distance)")
        ->capture_default_str();
    app.add_option("--edge-fade", ssrSettings.edgeFade, "fade reflections near the screen border (fraction)")
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (ssr == "off") {
        options.ssr.reset();
    } else if (auto tracer = passes::parseTracer(ssr)) {
        ssrSettings.tracer = *tracer;
        options.ssr = ssrSettings;
    } else {
        std::fprintf(stderr, "%s: unknown --ssr '%s' (off, linear-v0, linear-v1, linear-v2, hiz)\n",
                     program.c_str(), ssr.c_str());
        return 2;
    }
    if (auto v = passes::parseView(view)) {
        if (options.ssr)
            options.ssr->view = *v;
        else if (*v != passes::SsrView::Final) {
            std::fprintf(stderr, "%s: --view %s needs SSR on\n", program.c_str(), view.c_str());
            return 2;
        }
    } else {
        std::fprintf(stderr, "%s: unknown --view '%s' (final, reflection, hitmask, steps)\n", program.c_str(),
                     view.c_str());
        return 2;
    }
    if (options.compare && !options.ssr) {
        std::fprintf(stderr, "%s: --compare needs SSR on\n", program.c_str());
        return 2;
    }
    if (!camera.empty()) {
        options.camera = parseCameraPlacement(camera);
        if (!options.camera) {
            std::fprintf(stderr,
                         "%s: --camera must be x,y,z:tx,ty,tz (six numbers, position != target), got '%s'\n",
                         program.c_str(), camera.c_str());
            return 2;
        }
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
