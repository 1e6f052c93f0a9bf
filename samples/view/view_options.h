#pragma once
// glint-view's command line: the interactive settings it starts with, and the scripted
// options CI uses (--frames, --orbit, --camera-fixed, --screenshot).
#include "common/scene_frame.h"
#include "ssr/ssr_settings.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

namespace glint::view {

const char* pipelineName(passes::PipelineKind pipeline);

struct ViewOptions {
    std::string scene = "temple";
    std::string environment; // a Radiance .hdr equirect; "" = the procedural sky
    uint32_t width = 1280;   // initial window (framebuffer) size
    uint32_t height = 720;
    passes::PipelineKind pipeline = passes::PipelineKind::Deferred;
    bool ssrOn = true;
    passes::SsrSettings ssr;
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    std::string device;
    bool noAliasing = false;
    bool panel = true; // start with the panel shown (F1 toggles)

    // Scripted runs.
    uint32_t frames = 0;                    // present this many frames, then exit; 0: until the window closes
    bool orbit = false;                     // the camera circles the target on its own
    bool cameraFixed = false;               // the last frame uses the scene's own camera (glint-deferred's)
    std::string screenshot;                 // PNG of the last frame (needs --frames)
    bool screenshotPanel = false;           // keep the panel in that screenshot (README picture)
    std::string dot;                        // the last frame's compiled graph as DOT
    std::string pngPath = "glint-view.png"; // where the panel's "save PNG" writes
    std::string dotPath = "glint-view.dot"; // where the panel's "save DOT" writes
    bool cycle = false;                     // walk through pipelines, tracers and views (scripted_run.h)
    uint32_t resizeWidth = 0;               // resize the window to this halfway through --frames (0: no)
    uint32_t resizeHeight = 0;
    float reflectiveMetallic = 0.5f;
    float reflectiveRoughness = 0.35f;
};

// Parses argv. On --help or a usage error prints to stdout/stderr and returns the exit
// code (0 or 2); nothing else has happened yet, no window in particular.
std::optional<int> parseViewOptions(int argc, char** argv, ViewOptions& options);

} // namespace glint::view
