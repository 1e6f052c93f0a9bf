#include "host_frames.h"

#include "host_vulkan.h"

namespace glint::host {

HostFrames::HostFrames(VkDevice device, VkQueue queue, uint32_t queueFamily, uint32_t slots)
    : device_(device), queue_(queue) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily;
    vkCheck(vkCreateCommandPool(device, &poolInfo, nullptr, &pool_), "vkCreateCommandPool");
    commandBuffers_.resize(slots);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = slots;
    vkCheck(vkAllocateCommandBuffers(device, &alloc, commandBuffers_.data()), "vkAllocateCommandBuffers");
    for (uint32_t i = 0; i < slots; ++i) {
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT; // the first wait on each slot returns at once
        VkFence fence = VK_NULL_HANDLE;
        vkCheck(vkCreateFence(device, &fenceInfo, nullptr, &fence), "vkCreateFence");
        fences_.push_back(fence);
    }
}

HostFrames::~HostFrames() {
    vkDeviceWaitIdle(device_);
    for (VkFence f : fences_)
        vkDestroyFence(device_, f, nullptr);
    vkDestroyCommandPool(device_, pool_, nullptr);
}

VkCommandBuffer HostFrames::begin(uint32_t slot) {
    vkCheck(vkWaitForFences(device_, 1, &fences_[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences");
    vkCheck(vkResetFences(device_, 1, &fences_[slot]), "vkResetFences");
    VkCommandBuffer cmd = commandBuffers_[slot];
    vkCheck(vkResetCommandBuffer(cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkCheck(vkBeginCommandBuffer(cmd, &info), "vkBeginCommandBuffer");
    return cmd;
}

void HostFrames::submit(uint32_t slot) {
    VkCommandBuffer cmd = commandBuffers_[slot];
    vkCheck(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    vkCheck(vkQueueSubmit2(queue_, 1, &submit, fences_[slot]), "vkQueueSubmit2");
}

void HostFrames::waitAll() {
    vkCheck(vkWaitForFences(device_, slots(), fences_.data(), VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

} // namespace glint::host
