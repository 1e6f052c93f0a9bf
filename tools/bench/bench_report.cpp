#include "bench_report.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace glint::bench {
namespace {

nlohmann::json spreadJson(const Spread& s) {
    return {{"median_ms", s.median}, {"min_ms", s.min}, {"max_ms", s.max}, {"p90_ms", s.p90}};
}

std::string tracerLabel(const ConfigResult& r) {
    return r.tracer ? passes::tracerName(*r.tracer) : "off";
}

// "1.2e+11 (45 %)": a rate, and its fraction of the ceiling when one was measured.
std::string rate(double value, double fraction, const ceiling::CeilingResult* ceiling) {
    if (value <= 0)
        return "-";
    char text[64];
    if (ceiling)
        std::snprintf(text, sizeof(text), "%.3g (%.0f %%)", value, fraction * 100.0);
    else
        std::snprintf(text, sizeof(text), "%.3g", value);
    return text;
}

std::string cell(const Spread& s) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.3f [%.3f–%.3f]", s.median, s.min, s.max);
    return text;
}

} // namespace

Efficiency efficiencyOf(const ConfigResult& r, const ceiling::CeilingResult* ceiling) {
    Efficiency e;
    if (r.stepsCounted && r.ssr.median > 0)
        e.traceSamplesPerSecond = double(r.steps.totalSamples()) / (r.ssr.median * 1e-3);
    if (r.tracer == passes::SsrTracer::HiZ && r.hizBuild.median > 0) {
        double texels = 0;
        for (uint32_t w = r.width, h = r.height;; w = std::max(1u, w / 2), h = std::max(1u, h / 2)) {
            texels += double(w) * h;
            if (w == 1 && h == 1)
                break;
        }
        e.pyramidBytes = 4.0 * (double(r.width) * r.height + texels);
        e.pyramidBytesPerSecond = e.pyramidBytes / (r.hizBuild.median * 1e-3);
    }
    if (ceiling) {
        if (ceiling->peakDivergentFetchesPerSecond > 0)
            e.fractionOfDivergentPeak = e.traceSamplesPerSecond / ceiling->peakDivergentFetchesPerSecond;
        if (ceiling->bandwidthBytesPerSecond > 0)
            e.pyramidFractionOfBandwidth = e.pyramidBytesPerSecond / ceiling->bandwidthBytesPerSecond;
    }
    return e;
}

std::string resultsJson(const BenchContext& c, const std::vector<ConfigResult>& results) {
    nlohmann::json root{{"device", c.device},
                        {"driver", c.driver},
                        {"scene", c.scene},
                        {"pipeline", pipelineName(c.options->pipeline)},
                        {"warmup_frames", c.options->warmup},
                        {"measured_frames", c.options->frames},
                        {"results", nlohmann::json::array()}};
    for (const ConfigResult& r : results) {
        nlohmann::json j{
            {"width", r.width},
            {"height", r.height},
            {"tracer", tracerLabel(r)},
            {"max_iterations", r.maxIterations},
            {"workgroup", std::to_string(r.workgroupWidth) + "x" + std::to_string(r.workgroupHeight)},
            {"hiz_start_level", r.hizStartLevel},
            {"hiz_pyramid_build", passes::hiZBuildName(r.hizBuildKind)},
            {"hiz_build", spreadJson(r.hizBuild)},
            {"ssr_variant", r.variant.label},
            {"ssr_settings",
             {{"classify_tiles", r.settings.classifyTiles},
              {"min_trace_occupancy", r.settings.minTraceOccupancy},
              {"linear_batch", r.settings.linearBatch},
              {"half_resolution", r.settings.halfResolution},
              {"thickness_mode",
               r.settings.thicknessMode == passes::SsrThickness::ViewSpace ? "view" : "clip"},
              {"max_thickness", r.settings.maxThickness}}},
            {"ssr", spreadJson(r.ssr)},
            {"hiz_plus_ssr", spreadJson(r.ssrWithHiZ)},
            {"glossy", r.glossy},
            {"ssr_chain", spreadJson(r.glossyChain)},
            {"frame", spreadJson(r.frame)},
            {"plan_reused", r.measuredFrames > 0 && r.planReusedFrames == r.measuredFrames},
            {"plan_reused_frames", r.planReusedFrames}};
        for (const auto& [name, s] : r.passes)
            j["passes"][name] = spreadJson(s);
        if (r.stepsCounted)
            j["steps"] = {{"total_samples", r.steps.totalSamples()},
                          {"max_samples_per_pixel", r.steps.maxSamples},
                          {"traced_pixels", r.steps.tracedPixels},
                          {"hit_pixels", r.steps.hitPixels}};
        const Efficiency e = efficiencyOf(r, c.ceiling);
        j["trace_samples_per_second"] = e.traceSamplesPerSecond;
        j["pyramid_bytes_per_second"] = e.pyramidBytesPerSecond;
        if (c.ceiling) {
            j["fraction_of_divergent_fetch_peak"] = e.fractionOfDivergentPeak;
            j["pyramid_fraction_of_bandwidth"] = e.pyramidFractionOfBandwidth;
        }
        root["results"].push_back(j);
    }
    if (c.ceiling)
        root["ceiling"] = nlohmann::json::parse(ceiling::ceilingJson(*c.ceiling));
    return root.dump(2) + "\n";
}

std::string resultsMarkdown(const BenchContext& c, const std::vector<ConfigResult>& results) {
    std::string out;
    out += "Device: " + c.device + " (driver " + c.driver + "); scene: " + c.scene +
           "; pipeline: " + pipelineName(c.options->pipeline) + "; " + std::to_string(c.options->frames) +
           " measured frames after " + std::to_string(c.options->warmup) +
           " warm-up; GPU timestamps, ms, median [min–max]; SSR settings: the defaults (view-space "
           "thickness " +
           std::to_string(passes::SsrSettings{}.maxThickness) +
           ") with the variant's changes; SSR = tile classification + trace + upsample passes; SSR chain: "
           "SSR plus ssr-temporal and ssr-denoise for glossy rows (static camera).\n\n";
    out += "| size | tracer | variant | max iterations | workgroup | Hi-Z start | Hi-Z build | SSR | Hi-Z + "
           "SSR | SSR chain | frame | "
           "trace steps / frame | "
           "hit pixels | trace samples/s | pyramid B/s |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConfigResult& r : results) {
        const Efficiency e = efficiencyOf(r, c.ceiling);
        char steps[64] = "-", hits[32] = "-";
        if (r.stepsCounted) {
            std::snprintf(steps, sizeof(steps), "%.2fM", double(r.steps.totalSamples()) / 1e6);
            std::snprintf(hits, sizeof(hits), "%u", r.steps.hitPixels);
        }
        out += "| " + std::to_string(r.width) + "x" + std::to_string(r.height) + " | " + tracerLabel(r) +
               (r.glossy ? " glossy" : "") + " | " + (r.tracer ? r.variant.label : std::string("-")) + " | " +
               (r.tracer ? std::to_string(r.maxIterations) : std::string("-")) + " | " +
               (r.tracer ? std::to_string(r.workgroupWidth) + "x" + std::to_string(r.workgroupHeight)
                         : std::string("-")) +
               " | " +
               (r.tracer == passes::SsrTracer::HiZ ? std::to_string(r.hizStartLevel) : std::string("-")) +
               " | " +
               (r.tracer == passes::SsrTracer::HiZ
                    ? std::string(passes::hiZBuildName(r.hizBuildKind)) + " " + cell(r.hizBuild)
                    : std::string("-")) +
               " | " + (r.tracer ? cell(r.ssr) : std::string("-")) + " | " +
               (r.tracer ? cell(r.ssrWithHiZ) : std::string("-")) + " | " +
               (r.tracer ? cell(r.glossyChain) : std::string("-")) + " | " + cell(r.frame) + " | " + steps +
               " | " + hits + " | " + rate(e.traceSamplesPerSecond, e.fractionOfDivergentPeak, c.ceiling) +
               " | " + rate(e.pyramidBytesPerSecond, e.pyramidFractionOfBandwidth, c.ceiling) + " |\n";
    }
    uint32_t reused = 0, measured = 0;
    for (const ConfigResult& r : results) {
        reused += r.planReusedFrames;
        measured += r.measuredFrames;
    }
    out += "\nPlan reused: " + std::string(measured > 0 && reused == measured ? "yes" : "no") + " (" +
           std::to_string(reused) + " of " + std::to_string(measured) +
           " measured frames reused the previous frame's compiled plan: same declarations, no compile).\n";
    if (c.ceiling)
        out +=
            "\nFractions: trace samples/s of the divergent-ray peak fetch rate, pyramid bytes/s (depth read "
            "once, every level written once) of the bandwidth, both measured by glint-ceiling on this device "
            "in the same run:\n\n" +
            ceiling::ceilingMarkdown(*c.ceiling);
    return out;
}

} // namespace glint::bench
