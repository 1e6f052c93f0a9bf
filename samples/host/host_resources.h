#pragma once
// glint-host's images and buffers: plain VkImage/VkBuffer with a VkDeviceMemory each
// (a sample; an engine would sub-allocate). The render targets are what glint imports.
#include <cstdint>
#include <vulkan/vulkan.h>

namespace glint::host {

struct HostImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE; // colour, or the depth aspect alone (what SSR samples)
    // Depth-stencil formats: both aspects, the view the host renders with; else == view.
    VkImageView attachmentView = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    uint32_t width = 0;
    uint32_t height = 0;
};

struct HostBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // host-visible, coherent, mapped for its lifetime
};

bool isDepthFormat(VkFormat format);
bool hasStencil(VkFormat format);

HostImage createImage(VkPhysicalDevice physicalDevice, VkDevice device, VkFormat format, uint32_t width,
                      uint32_t height, VkImageUsageFlags usage);
void destroyImage(VkDevice device, HostImage& image);

HostBuffer createHostBuffer(VkPhysicalDevice physicalDevice, VkDevice device, VkDeviceSize size,
                            VkBufferUsageFlags usage);
void destroyBuffer(VkDevice device, HostBuffer& buffer);

} // namespace glint::host
