#pragma once
// The window's swapchain: format and present mode choice, one view per image, and
// recreation on resize. Images are imported into each frame's render graph (their
// layout in: UNDEFINED before their first present, PRESENT_SRC_KHR after; out:
// PRESENT_SRC_KHR), so this class records no barriers of its own.
#include "graph/render_graph.h"

#include <vector>
#include <vulkan/vulkan.h>

namespace glint::view {

class VulkanDevice;

// What the surface offers, as plain data, and the choices made from it.
VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& offered);
VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& offered, VkPresentModeKHR wanted);
const char* presentModeName(VkPresentModeKHR mode);

class Swapchain {
public:
    Swapchain(VulkanDevice& device, VkExtent2D framebuffer, VkPresentModeKHR wantedMode);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // The device must be idle (no frame in flight uses the old images).
    void recreate(VkExtent2D framebuffer);

    VkSwapchainKHR handle() const { return swapchain_; }
    VkFormat format() const { return format_.format; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
    VkImageUsageFlags usage() const { return usage_; }

    // Imports image `index` into `graph` as "swapchain" for one frame.
    graph::TextureHandle importImage(graph::RenderGraph& graph, uint32_t index) const;
    // Call after image `index` was queued for present: from then on it arrives in PRESENT_SRC_KHR.
    void markPresented(uint32_t index) { presented_[index] = true; }

private:
    void create(VkExtent2D framebuffer);
    void destroyViews();

    VulkanDevice& device_;
    VkPresentModeKHR wantedMode_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format_{};
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent_{};
    VkImageUsageFlags usage_ = 0;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<bool> presented_;
};

} // namespace glint::view
