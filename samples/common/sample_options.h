#pragma once
// Command-line options shared by glint-deferred and glint-forward.
#include "camera_option.h"
#include "camera_path.h"
#include "ssr/ssr_settings.h"

#include <cstdint>
#include <optional>
#include <string>

namespace glint::samples {

constexpr uint32_t kMaxSampleSize = 16384; // per side; the largest image size Vulkan devices commonly allow
constexpr uint64_t kMaxSampleFrames = 100000;
constexpr int64_t kMaxSsrIterations = 1000000;

struct SampleOptions {
    std::string scene = "temple"; // "temple" or a .gltf/.glb path
    uint32_t width = 1280;
    uint32_t height = 720;
    std::string out;
    std::string dot;  // compiled graph as Graphviz DOT ("" = none)
    std::string json; // compiled graph as JSON ("" = none)
    uint32_t frames = 1;
    std::string device;
    bool noAliasing = false;
    std::optional<passes::SsrSettings> ssr = passes::SsrSettings{}; // nullopt: --ssr off
    bool compare = false;                                           // write SSR on | off side by side
    // glTF reflection-mask rule (see scene::GltfOptions).
    float reflectiveMetallic = 0.5f;
    float reflectiveRoughness = 0.35f;
    std::optional<CameraPlacement> camera; // --camera; nullopt: the scene's own camera
    std::string environment;               // --environment: a Radiance .hdr equirect; "" = procedural sky
    CameraPath cameraPath = CameraPath::Static;
};

// Parses and checks argv (values, input file, output folders) before any work starts;
// on --help (exit 0) or a usage error (exit 2, message naming the option) prints to
// stdout/stderr and returns the exit code to leave with.
std::optional<int> parseOptions(int argc, char** argv, const std::string& program, SampleOptions& options);

} // namespace glint::samples
