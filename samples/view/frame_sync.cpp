#include "frame_sync.h"

#include "gpu/vk_check.h"

namespace glint::view {
namespace {

VkSemaphore createSemaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    gpu::check(vkCreateSemaphore(device, &info, nullptr, &s), "vkCreateSemaphore");
    return s;
}

} // namespace

FrameSync::FrameSync(VkDevice device, uint32_t queueFamily, uint32_t slots) : device_(device) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily;
    gpu::check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool_), "vkCreateCommandPool");
    commandBuffers_.resize(slots);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = slots;
    gpu::check(vkAllocateCommandBuffers(device, &alloc, commandBuffers_.data()), "vkAllocateCommandBuffers");
    for (uint32_t i = 0; i < slots; ++i) {
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT; // the first wait on each slot returns at once
        VkFence f = VK_NULL_HANDLE;
        gpu::check(vkCreateFence(device, &fenceInfo, nullptr, &f), "vkCreateFence");
        fences_.push_back(f);
        acquired_.push_back(createSemaphore(device));
    }
}

FrameSync::~FrameSync() {
    for (VkSemaphore s : finished_)
        vkDestroySemaphore(device_, s, nullptr);
    for (VkSemaphore s : acquired_)
        vkDestroySemaphore(device_, s, nullptr);
    for (VkFence f : fences_)
        vkDestroyFence(device_, f, nullptr);
    vkDestroyCommandPool(device_, pool_, nullptr);
}

void FrameSync::resizeImageSemaphores(uint32_t images) {
    while (finished_.size() > images) {
        vkDestroySemaphore(device_, finished_.back(), nullptr);
        finished_.pop_back();
    }
    while (finished_.size() < images)
        finished_.push_back(createSemaphore(device_));
}

void FrameSync::waitForSlot(uint32_t slot) const {
    gpu::check(vkWaitForFences(device_, 1, &fences_[slot], VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

void FrameSync::resetSlotFence(uint32_t slot) const {
    gpu::check(vkResetFences(device_, 1, &fences_[slot]), "vkResetFences");
}

} // namespace glint::view
