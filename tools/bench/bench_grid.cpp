#include "bench_grid.h"

namespace glint::bench {
namespace {

// SSR off depends on none of the SSR settings, and the linear tracers on none of the Hi-Z
// ones: such a combination is run once, with the first value of each list it ignores.
bool redundant(const BenchOptions& o, const BenchRunner::Config& c) {
    const bool ssrOff = !c.tracer;
    const bool hizIgnored = c.tracer != passes::SsrTracer::HiZ;
    const bool firstHiZ = c.hizStartLevel == o.hizStartLevels.front() && c.hizBuild == o.hizBuilds.front();
    if (hizIgnored && !firstHiZ)
        return true;
    if (!ssrOff)
        return false;
    return c.maxIterations != o.iterations.front() || c.workgroup != o.workgroups.front() ||
           c.variant.label != o.variants.front().label || c.glossy != o.glossy.front();
}

} // namespace

std::vector<BenchRunner::Config> benchConfigurations(const BenchOptions& o) {
    std::vector<BenchRunner::Config> configs;
    for (auto [w, h] : o.sizes)
        for (const auto& tracer : o.tracers)
            for (int iterations : o.iterations)
                for (auto workgroup : o.workgroups)
                    for (int hizStart : o.hizStartLevels)
                        for (passes::HiZBuild build : o.hizBuilds)
                            for (const SsrVariant& variant : o.variants)
                                for (bool glossy : o.glossy) {
                                    const BenchRunner::Config c{w,          h,         tracer,
                                                                iterations, workgroup, hizStart,
                                                                build,      glossy,    variant};
                                    if (redundant(o, c))
                                        continue;
                                    configs.push_back(c);
                                    configs.back().glossy = glossy && tracer; // SSR off has no glossy chain
                                }
    return configs;
}

} // namespace glint::bench
