#pragma once
// glint-view's loop: per frame it waits for the frame slot's fence, acquires a swapchain
// image, builds a render graph (the chosen pipeline, the present blit, the ImGui pass,
// a screenshot copy when asked), records it with GraphExecutor::record into the slot's
// command buffer, submits and presents. Two frames are in flight.
#include "camera.h"
#include "common/scene_frame.h"
#include "frame_sync.h"
#include "gpu/buffer.h"
#include "graph/executor.h"
#include "imgui_pass.h"
#include "panel.h"
#include "scene/scene_gpu.h"
#include "swapchain.h"
#include "view_options.h"
#include "vulkan_device.h"
#include "window.h"

#include <memory>
#include <string>
#include <vector>

namespace glint::view {

class ViewApp {
public:
    explicit ViewApp(const ViewOptions& options);
    ~ViewApp();
    // Runs until the window closes (or --frames are presented). Returns the exit code:
    // 0, or 3 when the validation layer reported errors or warnings.
    int run();

private:
    struct Slot {
        std::unique_ptr<gpu::Buffer> uniforms;
        std::unique_ptr<gpu::Buffer> readback; // screenshot pixels, while a capture is pending
        std::string capturePath;               // written once the slot's frame has completed
        VkFormat captureFormat = VK_FORMAT_UNDEFINED;
        VkExtent2D captureExtent{};
    };
    enum class FrameResult { Presented, Skipped };

    FrameResult frame(bool last);
    void recreateSwapchain();
    scene::Camera updateCamera(bool last);
    void finishCapture(Slot& slot);
    void updateStats(double now);

    ViewOptions options_;
    scene::Scene sceneData_; // loaded first: a bad file fails before any window opens
    Window window_;
    VulkanDevice device_;
    std::unique_ptr<scene::SceneGpu> scene_;
    std::unique_ptr<passes::EnvironmentMap> environment_; // --environment, else nullptr
    std::unique_ptr<Swapchain> swapchain_;
    std::unique_ptr<FrameSync> sync_;
    std::unique_ptr<graph::GraphExecutor> executor_;
    std::unique_ptr<passes::SceneFrame> sceneFrame_;
    graph::RenderGraph frameGraph_{{1, 1}}; // reset and declared again every frame
    std::unique_ptr<ImGuiSession> imgui_;
    std::unique_ptr<ImGuiPass> imguiPass_;
    std::vector<Slot> slots_;

    OrbitCamera camera_;
    PanelState panel_;
    PanelStats stats_;
    TimingSmoother timings_;
    bool panelVisible_ = true;
    bool f1WasDown_ = false;
    bool swapchainStale_ = false;
    uint64_t frameIndex_ = 0;
    uint64_t presented_ = 0;
    uint32_t swapchainRecreations_ = 0;
    double lastTime_ = 0.0;
    double fpsWindowStart_ = 0.0;
    uint64_t fpsWindowFrames_ = 0;
};

} // namespace glint::view
