#include "swapchain.h"

#include "core/error.h"
#include "gpu/vk_check.h"
#include "vulkan_device.h"

#include <algorithm>

namespace glint::view {

Swapchain::Swapchain(VulkanDevice& device, VkExtent2D framebuffer, VkPresentModeKHR wantedMode)
    : device_(device), wantedMode_(wantedMode) {
    create(framebuffer);
}

Swapchain::~Swapchain() {
    destroyViews();
    if (swapchain_)
        vkDestroySwapchainKHR(device_.device(), swapchain_, nullptr);
}

void Swapchain::recreate(VkExtent2D framebuffer) {
    create(framebuffer);
}

void Swapchain::destroyViews() {
    for (VkImageView v : views_)
        vkDestroyImageView(device_.device(), v, nullptr);
    views_.clear();
}

void Swapchain::create(VkExtent2D framebuffer) {
    VkPhysicalDevice gpu = device_.physicalDevice();
    VkSurfaceKHR surface = device_.surface();
    VkSurfaceCapabilitiesKHR caps;
    gpu::check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface, &caps),
               "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, formats.data());
    vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, nullptr);
    std::vector<VkPresentModeKHR> modes(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, modes.data());
    format_ = chooseSurfaceFormat(formats);
    presentMode_ = choosePresentMode(modes, wantedMode_);

    // The graph blits the composite into the image (transfer dst), ImGui draws on it
    // (colour attachment) and screenshots copy it out (transfer src).
    const VkImageUsageFlags needed = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & needed) != needed)
        throw Error("swapchain: the surface does not support colour-attachment + transfer src/dst images");
    usage_ = needed;
    if (caps.currentExtent.width != UINT32_MAX)
        extent_ = caps.currentExtent;
    else
        extent_ = {std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                   std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    uint32_t images = caps.minImageCount + 1;
    if (caps.maxImageCount > 0)
        images = std::min(images, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = images;
    info.imageFormat = format_.format;
    info.imageColorSpace = format_.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = usage_;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = presentMode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    gpu::check(vkCreateSwapchainKHR(device_.device(), &info, nullptr, &created), "vkCreateSwapchainKHR");
    destroyViews();
    if (swapchain_)
        vkDestroySwapchainKHR(device_.device(), swapchain_, nullptr);
    swapchain_ = created;

    vkGetSwapchainImagesKHR(device_.device(), swapchain_, &count, nullptr);
    images_.resize(count);
    vkGetSwapchainImagesKHR(device_.device(), swapchain_, &count, images_.data());
    presented_.assign(count, false);
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format_.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView v = VK_NULL_HANDLE;
        gpu::check(vkCreateImageView(device_.device(), &view, nullptr, &v), "vkCreateImageView(swapchain)");
        views_.push_back(v);
    }
}

graph::TextureHandle Swapchain::importImage(graph::RenderGraph& graph, uint32_t index) const {
    graph::ExternalImage image;
    image.image = images_[index];
    image.view = views_[index];
    image.format = format_.format;
    image.extent = {extent_.width, extent_.height};
    image.usage = usage_;
    graph::ImportedState state;
    // The acquire semaphore is waited on at ALL_COMMANDS, so the graph's first barrier
    // (its layout transition) starts from there and chains after the acquire.
    state.initialLayout = presented_[index] ? VK_IMAGE_LAYOUT_PRESENT_SRC_KHR : VK_IMAGE_LAYOUT_UNDEFINED;
    state.initialStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    state.initialAccess = VK_ACCESS_2_NONE;
    state.hasContent = false; // every frame overwrites the whole image
    // Presentation needs no access mask: the render-finished semaphore (signalled at
    // ALL_COMMANDS) makes the writes visible to the presentation engine.
    state.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    state.finalStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    state.finalAccess = VK_ACCESS_2_NONE;
    return graph.importTexture("swapchain", image, state);
}

} // namespace glint::view
