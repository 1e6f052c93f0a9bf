// glint-ceiling: measures the device's peak ray-fetch rate and bandwidth (see
// ceiling_probe.h) and writes them as Markdown (stdout) and optionally JSON.
#include "ceiling_probe.h"
#include "command_line.h"
#include "exit_codes.h"
#include "gpu/context.h"
#include "graph/graph_export.h"
#include "number_parse.h"

#include <CLI/CLI.hpp>
#include <cstdio>

using namespace glint;

int main(int argc, char** argv) {
    CLI::App app{"glint-ceiling: peak point-sampled fetch rate along per-pixel rays, and bandwidth"};
    app.footer(cli::exitCodesHelp());
    ceiling::CeilingOptions options;
    std::string size = "3840x2160", steps = std::to_string(options.steps),
                frames = std::to_string(options.frames);
    std::string json, device;
    app.add_option("--size", size, "WxH of the screen the rays walk (1..16384 each)")->capture_default_str();
    app.add_option("--steps", steps, "fetches per ray (1..100000)")->capture_default_str();
    app.add_option("--frames", frames, "measured frames (1..10000)")->capture_default_str();
    app.add_option("--json", json, "write the results as JSON");
    app.add_option("--device", device, "Vulkan device name substring");
    if (auto code = cli::parseCommandLine(app, "glint-ceiling", argc, argv, [&] {
            const cli::Size2 s = cli::parseSize("--size", size, 1, 16384);
            options.width = s.width;
            options.height = s.height;
            options.steps = static_cast<uint32_t>(cli::parseUnsigned("--steps", steps, 1, 100000));
            options.frames = static_cast<uint32_t>(cli::parseUnsigned("--frames", frames, 1, 10000));
            cli::requireWritableOutput("--json", json);
        }))
        return *code;
    try {
        gpu::ContextOptions contextOptions;
        contextOptions.deviceFilter = device;
        gpu::Context context(contextOptions);
        const ceiling::CeilingResult result = ceiling::measureCeiling(context, options);
        std::fputs(ceiling::ceilingMarkdown(result).c_str(), stdout);
        if (!json.empty())
            graph::writeTextFile(json, ceiling::ceilingJson(result));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-ceiling: error: %s\n", e.what());
        return cli::kExitFailure;
    }
    return cli::kExitOk;
}
