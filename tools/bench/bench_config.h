#pragma once
// What glint-bench measures: every combination of size x tracer x iteration cap.
#include "common/scene_frame.h"
#include "ssr/ssr_settings.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glint::bench {

using passes::PipelineKind;

// SSR performance settings to compare (issue #12), applied over SsrSettings' defaults.
// Written "default" or key=value changes joined by '+': tiles=on|off, exit=K (minimum
// trace occupancy, lanes), batch=2|4 (linear v1/v2), half=on|off (half-resolution trace).
struct SsrVariant {
    std::string label = "default";
    std::optional<bool> classifyTiles;
    std::optional<uint32_t> minTraceOccupancy;
    std::optional<uint32_t> linearBatch;
    std::optional<bool> halfResolution;
    // Issue #10's per-sample tests and guards, to price each one (all on by default).
    std::optional<bool> crossingTest, depthPlaneTest, rejectBackFaces, traceTowardCamera, refineHits;
    std::optional<passes::SsrThickness> thicknessMode; // with its default window (0.03 view, 0.001 clip)
    void applyTo(passes::SsrSettings& settings) const;
};

// Parses one variant; throws cli::UsageError naming --ssr-variants.
SsrVariant parseSsrVariant(const std::string& text);

struct BenchOptions {
    std::vector<std::pair<uint32_t, uint32_t>> sizes{{1920, 1080}};
    std::vector<std::optional<passes::SsrTracer>> tracers{passes::SsrTracer::LinearV2}; // nullopt: SSR off
    std::vector<int> iterations{2000};
    std::vector<std::pair<uint32_t, uint32_t>> workgroups{{8, 16}};            // SSR tracing workgroup shapes
    std::vector<int> hizStartLevels{2};                                        // Hi-Z tracer only
    std::vector<passes::HiZBuild> hizBuilds{passes::HiZBuild::SingleDispatch}; // Hi-Z tracer only
    std::vector<bool> glossy{false}; // glossy SSR (GGX rays + temporal + denoise) off / on
    std::vector<SsrVariant> variants{SsrVariant{}};
    bool ceiling = false; // measure the device's ceiling (glint-ceiling) and report against it
    PipelineKind pipeline = PipelineKind::Deferred;
    std::string scene = "temple";
    std::string environment; // a Radiance .hdr equirect; "" = the procedural sky
    uint32_t warmup = 5;
    uint32_t frames = 30;
    std::string json;
    std::string markdown;
    std::string device;
    bool countSteps = true; // a separate instrumented frame per configuration
};

// Parses and checks argv (values, scene file, output folders) before any work starts;
// returns the exit code when the program should stop (--help: 0, usage error: 2).
std::optional<int> parseBenchOptions(int argc, char** argv, BenchOptions& options);

const char* pipelineName(PipelineKind kind);

} // namespace glint::bench
