#pragma once
// The on-screen panel (Dear ImGui): what to render (pipeline, tracer, debug view, every
// SsrSettings field, aliasing), what it costs (per-pass GPU times, smoothed; transient
// memory with and without aliasing) and buttons that save the frame as PNG and the graph
// as DOT. It edits a PanelState; the app loop applies it.
#include "common/scene_frame.h"
#include "graph/executor.h"

#include <map>
#include <string>
#include <vector>

struct GLFWwindow;

namespace glint::view {

struct PanelState {
    passes::PipelineKind pipeline = passes::PipelineKind::Deferred;
    bool ssrOn = true;
    passes::SsrSettings ssr;
    bool aliasing = true;
    std::string pngPath = "glint-view.png";
    std::string dotPath = "glint-view.dot";
    // Set by the panel's buttons; the app loop clears them once done.
    bool savePng = false;
    bool saveDot = false;
    bool resetCamera = false;
};

struct PanelStats {
    std::string device;
    std::string presentMode;
    uint32_t width = 0, height = 0;
    bool cpuTimestamps = false; // lavapipe: "GPU" times are CPU time
    double framesPerSecond = 0.0;
    uint64_t bytesWithAliasing = 0;
    uint64_t bytesWithoutAliasing = 0;
    std::string message; // the last save, or an error
};

// Exponential moving average of each pass's time: readable while it moves every frame.
class TimingSmoother {
public:
    void add(const std::vector<graph::PassTiming>& timings, double frameMilliseconds);
    // In the order of the latest frame's passes.
    const std::vector<std::pair<std::string, double>>& passes() const { return ordered_; }
    double frameMilliseconds() const { return frame_; }

private:
    std::map<std::string, double> average_;
    std::vector<std::pair<std::string, double>> ordered_;
    double frame_ = 0.0;
};

// The ImGui context and its GLFW backend for one window.
class ImGuiSession {
public:
    explicit ImGuiSession(GLFWwindow* window);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
    void newFrame();
};

// Builds the panel window for this frame (between ImGui::NewFrame and ImGui::Render).
void drawPanel(PanelState& state, const PanelStats& stats, const TimingSmoother& timings);

} // namespace glint::view
