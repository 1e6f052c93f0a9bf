#include "view_app.h"

#include "common/formats.h"
#include "core/log.h"
#include "exit_codes.h"
#include "gpu/vk_check.h"
#include "graph/graph_export.h"
#include "present_passes.h"
#include "scene/builtin_scenes.h"
#include "scene/frame_uniforms.h"
#include "scene/gltf_loader.h"
#include "scripted_run.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <cstdio>
#include <imgui.h>

namespace glint::view {

using namespace graph;

namespace {

constexpr uint32_t kFramesInFlight = 2;
constexpr float kOrbitPerFrame = 6.2831853f / 240.0f; // --orbit: one turn in 240 frames

scene::Scene loadScene(const ViewOptions& o) {
    return o.scene == "temple" ? scene::makeTempleScene()
                               : scene::loadGltf(o.scene, {o.reflectiveMetallic, o.reflectiveRoughness});
}

// The frame's uniforms for `camera`: only camera and light are read, so no mesh is copied.
scene::FrameUniforms uniformsFor(const scene::Scene& scene, const scene::Camera& camera, VkExtent2D extent) {
    scene::Scene view;
    view.camera = camera;
    view.light = scene.light;
    return scene::makeFrameUniforms(view, extent.width, extent.height);
}

float key(GLFWwindow* w, int plus, int minus) {
    return float(glfwGetKey(w, plus) == GLFW_PRESS) - float(glfwGetKey(w, minus) == GLFW_PRESS);
}

} // namespace

ViewApp::ViewApp(const ViewOptions& options)
    : options_(options), sceneData_(loadScene(options)), window_(options.width, options.height, "glint-view"),
      device_(window_, options.device), camera_(sceneData_.camera) {
    gpu::Context& context = device_.context();
    scene_ = std::make_unique<scene::SceneGpu>(context, sceneData_);
    if (!options.environment.empty())
        environment_ = passes::EnvironmentMap::load(context, options.environment);
    window_.waitWhileMinimised();
    swapchain_ = std::make_unique<Swapchain>(device_, window_.framebufferSize(), options.presentMode);
    sync_ = std::make_unique<FrameSync>(device_.device(), device_.queueFamily(), kFramesInFlight);
    sync_->resizeImageSemaphores(swapchain_->imageCount());
    executor_ = std::make_unique<GraphExecutor>(context, kFramesInFlight);
    sceneFrame_ = std::make_unique<passes::SceneFrame>(context);
    imgui_ = std::make_unique<ImGuiSession>(window_.handle());
    imguiPass_ = std::make_unique<ImGuiPass>(context, *executor_, swapchain_->format(), kFramesInFlight);
    slots_.resize(kFramesInFlight);
    for (Slot& s : slots_)
        s.uniforms =
            std::make_unique<gpu::Buffer>(context, sizeof(scene::FrameUniforms),
                                          VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::Upload);
    panel_.pipeline = options.pipeline;
    panel_.ssrOn = options.ssrOn;
    panel_.ssr = options.ssr;
    panel_.aliasing = !options.noAliasing;
    panel_.pngPath = options.pngPath;
    panel_.dotPath = options.dotPath;
    panelVisible_ = options.panel;
    stats_.device = context.deviceName() + " (" + context.driverDescription() + ")";
    stats_.cpuTimestamps = context.isCpuDevice();
}

ViewApp::~ViewApp() {
    if (device_.device())
        vkDeviceWaitIdle(device_.device()); // nothing in flight may outlive its buffers
}

void ViewApp::recreateSwapchain() {
    window_.waitWhileMinimised();
    if (window_.shouldClose())
        return;
    gpu::check(vkDeviceWaitIdle(device_.device()), "vkDeviceWaitIdle");
    swapchain_->recreate(window_.framebufferSize());
    ++swapchainRecreations_;
    sync_->resizeImageSemaphores(swapchain_->imageCount());
    swapchainStale_ = false;
}

scene::Camera ViewApp::updateCamera(bool last) {
    const double now = glfwGetTime();
    CameraInput in;
    in.seconds = float(now - lastTime_);
    lastTime_ = now;
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureMouse) {
        if (io.MouseDown[0]) {
            in.dragX = io.MouseDelta.x;
            in.dragY = io.MouseDelta.y;
        }
        in.wheel = io.MouseWheel;
    }
    GLFWwindow* w = window_.handle();
    if (!io.WantCaptureKeyboard) {
        in.forward = key(w, GLFW_KEY_W, GLFW_KEY_S);
        in.right = key(w, GLFW_KEY_D, GLFW_KEY_A);
        in.up = key(w, GLFW_KEY_E, GLFW_KEY_Q);
    }
    if (panel_.resetCamera)
        camera_.reset();
    panel_.resetCamera = false;
    camera_.update(in);
    if (options_.orbit)
        camera_.orbit(kOrbitPerFrame);
    // The scripted comparison shot uses the scene's camera exactly, as glint-deferred does.
    return last && options_.cameraFixed ? sceneData_.camera : camera_.camera();
}

void ViewApp::finishCapture(Slot& slot) {
    if (slot.capturePath.empty())
        return;
    try {
        io::writePng(slot.capturePath,
                     screenshotImage(*slot.readback, slot.captureFormat, slot.captureExtent));
        stats_.message = "wrote " + slot.capturePath;
        std::printf("wrote %s\n", slot.capturePath.c_str());
    } catch (const std::exception& e) {
        if (slot.capturePath == options_.screenshot)
            throw;                 // the scripted run asked for this file: fail with exit 1
        stats_.message = e.what(); // a typo in the panel's path: show it, keep running
        std::fprintf(stderr, "glint-view: %s\n", e.what());
    }
    slot.capturePath.clear();
}

void ViewApp::updateStats(double now) {
    ++fpsWindowFrames_;
    if (now - fpsWindowStart_ >= 0.5) {
        stats_.framesPerSecond = double(fpsWindowFrames_) / (now - fpsWindowStart_);
        fpsWindowStart_ = now;
        fpsWindowFrames_ = 0;
    }
    const VkExtent2D e = swapchain_->extent();
    stats_.width = e.width;
    stats_.height = e.height;
    stats_.presentMode = presentModeName(swapchain_->presentMode());
    stats_.bytesWithAliasing = executor_->plan().memory.bytesWithAliasing;
    stats_.bytesWithoutAliasing = executor_->plan().memory.bytesWithoutAliasing;
}

ViewApp::FrameResult ViewApp::frame(bool last) {
    glfwPollEvents();
    GLFWwindow* w = window_.handle();
    const bool f1 = glfwGetKey(w, GLFW_KEY_F1) == GLFW_PRESS;
    if (f1 && !f1WasDown_)
        panelVisible_ = !panelVisible_;
    f1WasDown_ = f1;
    if (glfwGetKey(w, GLFW_KEY_ESCAPE) == GLFW_PRESS)
        glfwSetWindowShouldClose(w, GLFW_TRUE);
    if (window_.takeResized() || swapchainStale_)
        recreateSwapchain();
    if (window_.shouldClose())
        return FrameResult::Skipped;

    // The slot's previous frame must have completed before anything of it is reused
    // (GraphExecutor::record's contract, our uniforms, ImGui buffers and readback).
    const uint32_t slotIndex = uint32_t(frameIndex_ % kFramesInFlight);
    Slot& slot = slots_[slotIndex];
    sync_->waitForSlot(slotIndex);
    finishCapture(slot);

    uint32_t image = 0;
    const VkResult acquired = vkAcquireNextImageKHR(device_.device(), swapchain_->handle(), UINT64_MAX,
                                                    sync_->imageAcquired(slotIndex), VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        swapchainStale_ = true;
        return FrameResult::Skipped;
    }
    if (acquired != VK_SUBOPTIMAL_KHR)
        gpu::check(acquired, "vkAcquireNextImageKHR");
    sync_->resetSlotFence(slotIndex);

    imgui_->newFrame();
    const bool showPanel =
        panelVisible_ && !(last && !options_.screenshot.empty() && !options_.screenshotPanel);
    if (showPanel)
        drawPanel(panel_, stats_, timings_);
    ImGui::Render();
    const scene::Camera camera = updateCamera(last);

    const VkExtent2D extent = swapchain_->extent();
    const scene::FrameUniforms uniforms = uniformsFor(sceneData_, camera, extent);
    slot.uniforms->upload(&uniforms, sizeof(uniforms));

    // One graph, reset every frame: a frame like the last one declares without allocating.
    // The executor has recorded the previous frame's graph before this point.
    frameGraph_.reset({extent.width, extent.height});
    RenderGraph& graph = frameGraph_;
    const auto uniformHandle =
        graph.importBuffer("frame-uniforms", *slot.uniforms, ImportedState::hostWritten());
    auto target = swapchain_->importImage(graph, image);
    // The composite's output is a transient; its memory aliases freed G-buffer targets. (An
    // earlier memory plan let it take over a slot waiting only for the SSR statistics buffer
    // that had taken that slot before it; the take-over now waits for every earlier occupant.)
    const auto output = graph.createTexture("view-output", {passes::kOutputFormat, TextureSize::relative()});
    std::optional<passes::SsrSettings> ssr;
    if (panel_.ssrOn)
        ssr = panel_.ssr;
    std::string problem;
    try {
        passes::validateSettings(panel_.ssr);
    } catch (const std::exception& e) {
        problem = e.what(); // a half-edited setting: show it and render without SSR
        ssr.reset();
    }
    passes::SceneFrameRequest request;
    request.pipeline = panel_.pipeline;
    request.ssr = ssr;
    request.camera = passes::ssrCamera(uniforms);
    request.environment = environment_.get();
    const auto shown =
        sceneFrame_
            ->addTo(graph, {.scene = scene_.get(), .frameUniforms = uniformHandle, .output = output}, request)
            .output;
    target = addPresentBlit(graph, shown, target);
    // Saved frames show the rendering without the panel (copied before the ImGui pass),
    // except the --screenshot-panel picture.
    const bool capture = panel_.savePng || (last && !options_.screenshot.empty());
    const bool captureWithPanel = last && options_.screenshotPanel;
    auto addCapture = [&] {
        const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
        if (!slot.readback || slot.readback->size() < bytes)
            slot.readback = std::make_unique<gpu::Buffer>(
                device_.context(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback);
        const auto readback = graph.importBuffer("screenshot", *slot.readback, ImportedState::readByHost());
        addScreenshotCopy(graph, target, readback);
        slot.capturePath = last && !options_.screenshot.empty() ? options_.screenshot : panel_.pngPath;
        slot.captureFormat = swapchain_->format();
        slot.captureExtent = extent;
    };
    if (capture && !captureWithPanel)
        addCapture();
    if (showPanel)
        target = imguiPass_->addTo(graph, target, *ImGui::GetDrawData(), slotIndex);
    if (capture && captureWithPanel)
        addCapture();
    panel_.savePng = false;

    VkCommandBuffer cmd = sync_->commandBuffer(slotIndex);
    gpu::check(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    gpu::check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    ExecuteOptions executeOptions;
    executeOptions.aliasing = panel_.aliasing;
    const CompiledGraph& plan = executor_->record(graph, cmd, executeOptions);
    gpu::check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    if (panel_.saveDot || (last && !options_.dot.empty())) {
        const std::string path = last && !options_.dot.empty() ? options_.dot : panel_.dotPath;
        try {
            writeTextFile(path, exportDot(graph.desc(), plan));
            stats_.message = "wrote " + path;
        } catch (const std::exception& e) {
            if (last && !options_.dot.empty())
                throw;                 // the scripted run asked for it: fail
            stats_.message = e.what(); // a typo in the panel's path: show it, keep running
        }
    }
    panel_.saveDot = false;
    if (!problem.empty())
        stats_.message = problem;

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = sync_->imageAcquired(slotIndex);
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT; // matches the import's initial stage
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = sync_->renderFinished(image);
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    gpu::check(vkQueueSubmit2(device_.queue(), 1, &submit, sync_->fence(slotIndex)), "vkQueueSubmit2");
    ++frameIndex_;

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    const VkSemaphore finished = sync_->renderFinished(image);
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &finished;
    const VkSwapchainKHR swapchain = swapchain_->handle();
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &image;
    const VkResult presentedResult = vkQueuePresentKHR(device_.queue(), &present);
    swapchain_->markPresented(image);
    if (presentedResult == VK_ERROR_OUT_OF_DATE_KHR || presentedResult == VK_SUBOPTIMAL_KHR)
        swapchainStale_ = true;
    else
        gpu::check(presentedResult, "vkQueuePresentKHR");

    // Times of this slot's previous frame, read when it was recorded again (no wait);
    // before each slot has run once they are the font upload's.
    if (frameIndex_ > kFramesInFlight)
        timings_.add(executor_->timings(), executor_->frameMilliseconds());
    updateStats(glfwGetTime());
    return FrameResult::Presented;
}

int ViewApp::run() {
    lastTime_ = fpsWindowStart_ = glfwGetTime();
    const PanelState start = panel_;
    while (!window_.shouldClose() && (options_.frames == 0 || presented_ < options_.frames)) {
        const bool last = options_.frames != 0 && presented_ + 1 == options_.frames;
        if (options_.cycle)
            applyCycleStep(panel_, start, uint32_t(presented_ / kCycleFramesPerStep),
                           presented_ % kCycleFramesPerStep == 0);
        if (options_.resizeWidth != 0 && presented_ == options_.frames / 2)
            glfwSetWindowSize(window_.handle(), int(options_.resizeWidth), int(options_.resizeHeight));
        if (frame(last) == FrameResult::Presented)
            ++presented_;
    }
    gpu::check(vkDeviceWaitIdle(device_.device()), "vkDeviceWaitIdle");
    for (Slot& s : slots_)
        finishCapture(s);
    std::printf("device: %s\n", stats_.device.c_str());
    std::printf("presented %llu frame(s) at %ux%u, present mode %s, pipeline %s, ssr %s\n",
                static_cast<unsigned long long>(presented_), swapchain_->extent().width,
                swapchain_->extent().height, presentModeName(swapchain_->presentMode()),
                pipelineName(panel_.pipeline), panel_.ssrOn ? passes::tracerName(panel_.ssr.tracer) : "off");
    std::printf("swapchain recreated %u time(s)\n", swapchainRecreations_);
    if (device_.validationEnabled()) {
        const std::size_t errors = device_.validationLog().count(gpu::MessageSeverity::Error);
        const std::size_t warnings = device_.validationLog().count(gpu::MessageSeverity::Warning);
        std::printf("validation: %zu error(s), %zu warning(s)\n", errors, warnings);
        if (errors + warnings > 0) {
            std::fprintf(stderr, "glint-view: the validation layer reported problems:\n%s\n",
                         gpu::formatMessages(device_.validationLog().takeProblems()).c_str());
            return cli::kExitValidation;
        }
    }
    return cli::kExitOk;
}

} // namespace glint::view
