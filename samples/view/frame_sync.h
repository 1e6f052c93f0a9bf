#pragma once
// The host side of frames in flight: per slot a command buffer, a fence and an
// image-acquired semaphore; per swapchain image a render-finished semaphore (an image's
// present may still wait on it when the slot comes round again, so it cannot be per slot).
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::view {

class FrameSync {
public:
    FrameSync(VkDevice device, uint32_t queueFamily, uint32_t slots);
    ~FrameSync();
    FrameSync(const FrameSync&) = delete;
    FrameSync& operator=(const FrameSync&) = delete;

    // The device must be idle.
    void resizeImageSemaphores(uint32_t images);

    // Waits until the slot's last frame has completed (its fence), without resetting it.
    void waitForSlot(uint32_t slot) const;
    void resetSlotFence(uint32_t slot) const;

    VkCommandBuffer commandBuffer(uint32_t slot) const { return commandBuffers_[slot]; }
    VkFence fence(uint32_t slot) const { return fences_[slot]; }
    VkSemaphore imageAcquired(uint32_t slot) const { return acquired_[slot]; }
    VkSemaphore renderFinished(uint32_t image) const { return finished_[image]; }

private:
    VkDevice device_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> commandBuffers_;
    std::vector<VkFence> fences_;
    std::vector<VkSemaphore> acquired_;
    std::vector<VkSemaphore> finished_;
};

} // namespace glint::view
