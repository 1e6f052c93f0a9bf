#pragma once
// glint-host's command line: what to render (size, frames, tracer, camera), the host's
// depth format and whether to run under the validation layer.
#include "camera_option.h"
#include "ssr/ssr_settings.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

namespace glint::host {

struct HostOptions {
    uint32_t width = 1280;
    uint32_t height = 720;
    uint32_t frames = 5;
    std::string out = "glint-host.png";
    passes::SsrTracer tracer = passes::SsrSettings{}.tracer;
    std::optional<samples::CameraPlacement> camera; // nullopt: the temple's own camera
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;    // or VK_FORMAT_D24_UNORM_S8_UINT
    bool reversedZ = false;                         // near at depth 1, far at 0 (many engines' default)
    bool validation = false; // Khronos layer + synchronization validation; exit 3 on any message
};

// Parses and checks argv before any Vulkan call; returns the exit code to leave with on
// --help (0) or a usage error (2, the message names the option), else nullopt.
std::optional<int> parseHostOptions(int argc, char** argv, HostOptions& options);

} // namespace glint::host
