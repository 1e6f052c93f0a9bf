#pragma once
// The host side of frames in flight: per slot a command buffer and a fence. No
// semaphores: glint-host presents nothing, and all its work goes to one queue in
// submission order, so the fence (host waits for the GPU) is the only sync it needs.
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::host {

class HostFrames {
public:
    HostFrames(VkDevice device, VkQueue queue, uint32_t queueFamily, uint32_t slots);
    ~HostFrames(); // waits for the device first: nothing may still run on what it frees
    HostFrames(const HostFrames&) = delete;
    HostFrames& operator=(const HostFrames&) = delete;

    uint32_t slots() const { return static_cast<uint32_t>(commandBuffers_.size()); }
    // Waits until the slot's previous frame has completed, then begins its command buffer.
    VkCommandBuffer begin(uint32_t slot);
    // Ends the slot's command buffer and submits it, signalling the slot's fence.
    void submit(uint32_t slot);
    void waitAll();

private:
    VkDevice device_;
    VkQueue queue_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> commandBuffers_;
    std::vector<VkFence> fences_;
};

} // namespace glint::host
