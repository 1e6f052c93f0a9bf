// glint-bench: renders the built-in scene (or a glTF) for warm-up plus N frames per
// configuration and reports GPU time per pass (median and spread), Hi-Z build, SSR and
// whole frame, plus trace steps from a separate instrumented frame. JSON + Markdown.
#include "bench_config.h"
#include "bench_grid.h"
#include "bench_report.h"
#include "bench_runner.h"
#include "common/environment_map.h"
#include "exit_codes.h"
#include "graph/graph_export.h"
#include "run_outcome.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"

#include <algorithm>
#include <cstdio>
#include <optional>

using namespace glint;

int main(int argc, char** argv) {
    bench::BenchOptions options;
    if (auto exitCode = bench::parseBenchOptions(argc, argv, options))
        return *exitCode;
    try {
        gpu::ContextOptions contextOptions;
        contextOptions.deviceFilter = options.device;
        gpu::Context context(contextOptions);
        const scene::Scene scene =
            options.scene == "temple" ? scene::makeTempleScene() : scene::loadGltf(options.scene);
        std::optional<ceiling::CeilingResult> ceiling;
        if (options.ceiling) {
            // At the largest size measured: the rate a tracer can reach there.
            const auto largest =
                *std::max_element(options.sizes.begin(), options.sizes.end(), [](auto a, auto b) {
                    return uint64_t(a.first) * a.second < uint64_t(b.first) * b.second;
                });
            ceiling::CeilingOptions probe;
            probe.width = largest.first;
            probe.height = largest.second;
            std::fprintf(stderr, "glint-bench: ceiling at %ux%u\n", probe.width, probe.height);
            ceiling = ceiling::measureCeiling(context, probe);
        }
        std::unique_ptr<passes::EnvironmentMap> environment;
        if (!options.environment.empty())
            environment = passes::EnvironmentMap::load(context, options.environment);
        bench::BenchRunner runner(context, scene, options.pipeline, environment.get());
        std::vector<bench::ConfigResult> results;
        for (const bench::BenchRunner::Config& c : bench::benchConfigurations(options)) {
            std::fprintf(stderr, "glint-bench: %ux%u %s%s %d %ux%u %d %s\n", c.width, c.height,
                         c.tracer ? passes::tracerName(*c.tracer) : "off", c.glossy ? " glossy" : "",
                         c.maxIterations, c.workgroup.first, c.workgroup.second, c.hizStartLevel,
                         c.variant.label.c_str());
            results.push_back(runner.run(c, options.warmup, options.frames, options.countSteps));
        }
        const std::string sceneLabel =
            environment ? scene.name + ", environment " + environment->name() : scene.name;
        const bench::BenchContext info{context.deviceName(), context.driverDescription(), sceneLabel,
                                       &options, ceiling ? &*ceiling : nullptr};
        const std::string table = bench::resultsMarkdown(info, results);
        std::fputs(table.c_str(), stdout);
        if (!options.json.empty())
            graph::writeTextFile(options.json, bench::resultsJson(info, results));
        if (!options.markdown.empty())
            graph::writeTextFile(options.markdown, table);
        return cli::exitCodeAfterRun("glint-bench", context.validationLog());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-bench: error: %s\n", e.what());
        return cli::kExitFailure;
    }
}
