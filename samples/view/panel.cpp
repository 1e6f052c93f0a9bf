#include "panel.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace glint::view {
namespace {

constexpr double kSmoothing = 0.9; // weight of the running average per new sample

const char* const kTracers[] = {"linear-v0", "linear-v1", "linear-v2", "hiz"};
const char* const kViews[] = {"final", "reflection", "hitmask", "steps"};
const char* const kThicknessModes[] = {"clip space", "view space"};
const char* const kComposites[] = {"fresnel", "article add"};

bool inputPath(const char* label, std::string& path) {
    char buffer[512];
    std::snprintf(buffer, sizeof(buffer), "%s", path.c_str());
    if (!ImGui::InputText(label, buffer, sizeof(buffer)))
        return false;
    path = buffer;
    return true;
}

void ssrControls(passes::SsrSettings& s) {
    int tracer = static_cast<int>(s.tracer);
    if (ImGui::Combo("tracer", &tracer, kTracers, 4))
        s.tracer = static_cast<passes::SsrTracer>(tracer);
    int view = static_cast<int>(s.view);
    if (ImGui::Combo("debug view", &view, kViews, 4))
        s.view = static_cast<passes::SsrView>(view);
    if (ImGui::Button("article settings"))
        s = passes::SsrSettings::article();
    ImGui::SameLine();
    if (ImGui::Button("defaults"))
        s = passes::SsrSettings{};
    ImGui::SliderInt("max iterations", &s.maxIterations, 1, 4000);
    int thickness = static_cast<int>(s.thicknessMode);
    if (ImGui::Combo("thickness in", &thickness, kThicknessModes, 2))
        s.thicknessMode = static_cast<passes::SsrThickness>(thickness);
    ImGui::SliderFloat("max thickness", &s.maxThickness, 0.00001f, 1.0f, "%.5f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("min advance (px)", &s.minAdvance, 0.0f, 4.0f, "%.2f");
    ImGui::Checkbox("reject back faces", &s.rejectBackFaces);
    ImGui::Checkbox("trace toward camera", &s.traceTowardCamera);
    ImGui::Checkbox("refine hits", &s.refineHits);
    ImGui::Checkbox("crossing test (linear)", &s.crossingTest);
    ImGui::Checkbox("depth-plane test", &s.depthPlaneTest);
    ImGui::SliderFloat("max roughness", &s.maxRoughness, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("edge fade", &s.edgeFade, 0.0f, 0.5f, "%.3f");
    ImGui::SliderFloat("max distance", &s.maxDistance, 0.1f, 200.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("distance fade", &s.distanceFade, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("toward-camera fade", &s.towardCameraFade, 0.0f, 1.0f, "%.2f");
    int composite = static_cast<int>(s.composite);
    if (ImGui::Combo("composite", &composite, kComposites, 2))
        s.composite = static_cast<passes::SsrComposite>(composite);
    ImGui::Checkbox("instrument (hit buffer, statistics)", &s.instrument);
    if (ImGui::TreeNode("performance")) {
        ImGui::Checkbox("classify tiles (indirect trace)", &s.classifyTiles);
        ImGui::Checkbox("half resolution", &s.halfResolution);
        int occupancy = static_cast<int>(s.minTraceOccupancy), batch = s.linearBatch == 2 ? 0 : 1;
        if (ImGui::SliderInt("early exit below K lanes (0: off)", &occupancy, 0, 64))
            s.minTraceOccupancy = static_cast<uint32_t>(occupancy);
        static const char* const kBatches[] = {"2", "4"};
        if (ImGui::Combo("linear batch", &batch, kBatches, 2))
            s.linearBatch = batch == 0 ? 2u : 4u;
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("Hi-Z tracer")) {
        ImGui::SliderInt("start level", &s.hizStartLevel, 0, 12);
        ImGui::SliderInt("stop level", &s.hizStopLevel, 0, 12);
        if (s.hizStopLevel > s.hizStartLevel)
            s.hizStopLevel = s.hizStartLevel; // the pass requires stop <= start
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("workgroup")) {
        int w = static_cast<int>(s.workgroupWidth), h = static_cast<int>(s.workgroupHeight);
        // 1..32 each, at most 1024 threads: what every device accepts.
        if (ImGui::SliderInt("width", &w, 1, 32))
            s.workgroupWidth = static_cast<uint32_t>(w);
        if (ImGui::SliderInt("height", &h, 1, 32))
            s.workgroupHeight = static_cast<uint32_t>(h);
        ImGui::TreePop();
    }
}

} // namespace

void TimingSmoother::add(const std::vector<graph::PassTiming>& timings, double frameMilliseconds) {
    ordered_.clear();
    for (const graph::PassTiming& t : timings) {
        auto [it, inserted] = average_.try_emplace(t.name, t.milliseconds);
        if (!inserted)
            it->second = kSmoothing * it->second + (1.0 - kSmoothing) * t.milliseconds;
        ordered_.emplace_back(t.name, it->second);
    }
    frame_ = frame_ == 0.0 ? frameMilliseconds : kSmoothing * frame_ + (1.0 - kSmoothing) * frameMilliseconds;
}

ImGuiSession::ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini in the user's directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);
}

ImGuiSession::~ImGuiSession() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiSession::newFrame() {
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void drawPanel(PanelState& state, const PanelStats& stats, const TimingSmoother& timings) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(390, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("glint-view (F1 hides)");
    ImGui::PushItemWidth(200);
    ImGui::TextWrapped("%s", stats.device.c_str());
    ImGui::Text("%ux%u, present %s, %.1f fps", stats.width, stats.height, stats.presentMode.c_str(),
                stats.framesPerSecond);

    int pipeline = state.pipeline == passes::PipelineKind::Deferred ? 0 : 1;
    ImGui::RadioButton("deferred", &pipeline, 0);
    ImGui::SameLine();
    ImGui::RadioButton("forward", &pipeline, 1);
    state.pipeline = pipeline == 0 ? passes::PipelineKind::Deferred : passes::PipelineKind::Forward;
    ImGui::Checkbox("SSR", &state.ssrOn);
    if (state.ssrOn && ImGui::CollapsingHeader("SSR settings", ImGuiTreeNodeFlags_DefaultOpen))
        ssrControls(state.ssr);

    if (ImGui::CollapsingHeader(stats.cpuTimestamps ? "pass times (CPU device: CPU time)"
                                                    : "pass times (GPU)",
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const auto& [name, ms] : timings.passes())
            ImGui::Text("%-18s %8.3f ms", name.c_str(), ms);
        ImGui::Text("%-18s %8.3f ms", "frame", timings.frameMilliseconds());
    }
    if (ImGui::CollapsingHeader("transient memory", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Text("with aliasing    %8.2f MiB", double(stats.bytesWithAliasing) / (1024.0 * 1024.0));
        ImGui::Text("without aliasing %8.2f MiB", double(stats.bytesWithoutAliasing) / (1024.0 * 1024.0));
        ImGui::Checkbox("aliasing", &state.aliasing);
    }
    if (ImGui::CollapsingHeader("save", ImGuiTreeNodeFlags_DefaultOpen)) {
        inputPath("png", state.pngPath);
        ImGui::SameLine();
        if (ImGui::Button("save PNG"))
            state.savePng = true;
        inputPath("dot", state.dotPath);
        ImGui::SameLine();
        if (ImGui::Button("save DOT"))
            state.saveDot = true;
        if (!stats.message.empty())
            ImGui::TextWrapped("%s", stats.message.c_str());
    }
    if (ImGui::Button("reset camera"))
        state.resetCamera = true;
    ImGui::TextWrapped("drag: orbit, wheel: zoom, WASD/QE: fly, F1: panel, Esc: quit");
    ImGui::PopItemWidth();
    ImGui::End();
}

} // namespace glint::view
