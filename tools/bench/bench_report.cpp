#include "bench_report.h"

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

std::string cell(const Spread& s) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.3f [%.3f–%.3f]", s.median, s.min, s.max);
    return text;
}

} // namespace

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
            {"workgroup", std::to_string(r.workgroupWidth) + "x" + std::to_string(r.workgroupHeight)},
            {"hiz_start_level", r.hizStartLevel},
            {"hiz_build", spreadJson(r.hizBuild)},
            {"ssr", spreadJson(r.ssr)},
            {"hiz_plus_ssr", spreadJson(r.ssrWithHiZ)},
            {"frame", spreadJson(r.frame)}};
        for (const auto& [name, s] : r.passes)
            j["passes"][name] = spreadJson(s);
        if (r.stepsCounted)
            j["steps"] = {{"total_samples", r.steps.totalSamples()},
                          {"max_samples_per_pixel", r.steps.maxSamples},
                          {"traced_pixels", r.steps.tracedPixels},
                          {"hit_pixels", r.steps.hitPixels}};
        root["results"].push_back(j);
    }
    return root.dump(2) + "\n";
}

std::string resultsMarkdown(const BenchContext& c, const std::vector<ConfigResult>& results) {
    std::string out;
    out += "Device: " + c.device + " (driver " + c.driver + "); scene: " + c.scene +
           "; pipeline: " + pipelineName(c.options->pipeline) + "; " + std::to_string(c.options->frames) +
           " measured frames after " + std::to_string(c.options->warmup) +
           " warm-up; GPU timestamps, ms, median [min–max]; MAX_THICKNESS 0.001.\n\n";
    out +=
        "| size | tracer | max iterations | workgroup | Hi-Z start | Hi-Z build | SSR | Hi-Z + SSR | frame | "
        "trace steps / frame | "
        "hit pixels |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConfigResult& r : results) {
        char steps[64] = "-", hits[32] = "-";
        if (r.stepsCounted) {
            std::snprintf(steps, sizeof(steps), "%.2fM", double(r.steps.totalSamples()) / 1e6);
            std::snprintf(hits, sizeof(hits), "%u", r.steps.hitPixels);
        }
        out += "| " + std::to_string(r.width) + "x" + std::to_string(r.height) + " | " + tracerLabel(r) +
               " | " + (r.tracer ? std::to_string(r.maxIterations) : std::string("-")) + " | " +
               (r.tracer ? std::to_string(r.workgroupWidth) + "x" + std::to_string(r.workgroupHeight)
                         : std::string("-")) +
               " | " +
               (r.tracer == passes::SsrTracer::HiZ ? std::to_string(r.hizStartLevel) : std::string("-")) +
               " | " + (r.tracer == passes::SsrTracer::HiZ ? cell(r.hizBuild) : std::string("-")) + " | " +
               (r.tracer ? cell(r.ssr) : std::string("-")) + " | " +
               (r.tracer ? cell(r.ssrWithHiZ) : std::string("-")) + " | " + cell(r.frame) + " | " + steps +
               " | " + hits + " |\n";
    }
    return out;
}

} // namespace glint::bench
