#pragma once
// The device's ceiling for SSR-like work, measured on the device it runs on: the peak
// rate of point-sampled R32F fetches when every pixel walks its own ray (coherent and
// divergent directions, several workgroup shapes) and the memory bandwidth of a
// full-screen read + write. glint-bench reports tracers and the Hi-Z build against it.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace glint::gpu {
class Context;
}

namespace glint::ceiling {

struct CeilingOptions {
    uint32_t width = 3840, height = 2160;
    uint32_t steps = 256; // fetches per ray
    uint32_t frames = 20; // measured frames (after 2 warm-up frames)
    std::vector<std::pair<uint32_t, uint32_t>> workgroups{{8, 8}, {16, 8}, {8, 16}, {16, 16}, {32, 8}};
};

struct FetchRate {
    bool divergent = false;
    std::pair<uint32_t, uint32_t> workgroup;
    double milliseconds = 0.0; // median
    double fetchesPerSecond = 0.0;
};

struct CeilingResult {
    std::string device, driver;
    CeilingOptions options;
    std::vector<FetchRate> rates;
    double peakCoherentFetchesPerSecond = 0.0; // best workgroup shape
    double peakDivergentFetchesPerSecond = 0.0;
    double streamMilliseconds = 0.0;
    double streamBytes = 0.0;
    double bandwidthBytesPerSecond = 0.0; // read + write
};

CeilingResult measureCeiling(gpu::Context& context, const CeilingOptions& options);

std::string ceilingJson(const CeilingResult& result);
std::string ceilingMarkdown(const CeilingResult& result);

} // namespace glint::ceiling
