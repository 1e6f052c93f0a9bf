#include "host_resources.h"

#include "core/error.h"
#include "host_vulkan.h"

namespace glint::host {
namespace {

uint32_t memoryType(VkPhysicalDevice physicalDevice, uint32_t allowed, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &props);
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted)
            return i;
    throw Error("glint-host: no memory type with properties " + std::to_string(wanted));
}

VkDeviceMemory allocate(VkPhysicalDevice physicalDevice, VkDevice device, const VkMemoryRequirements& req,
                        VkMemoryPropertyFlags wanted) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = req.size;
    info.memoryTypeIndex = memoryType(physicalDevice, req.memoryTypeBits, wanted);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    vkCheck(vkAllocateMemory(device, &info, nullptr, &memory), "vkAllocateMemory");
    return memory;
}

VkImageView createView(VkDevice device, VkImage image, VkFormat format, VkImageAspectFlags aspect) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image;
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = format;
    info.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    vkCheck(vkCreateImageView(device, &info, nullptr, &view), "vkCreateImageView");
    return view;
}

} // namespace

bool isDepthFormat(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D16_UNORM;
}

bool hasStencil(VkFormat format) {
    return format == VK_FORMAT_D24_UNORM_S8_UINT;
}

HostImage createImage(VkPhysicalDevice physicalDevice, VkDevice device, VkFormat format, uint32_t width,
                      uint32_t height, VkImageUsageFlags usage) {
    HostImage image;
    image.format = format;
    image.usage = usage;
    image.width = width;
    image.height = height;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    vkCheck(vkCreateImage(device, &info, nullptr, &image.image), "vkCreateImage");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, image.image, &req);
    image.memory = allocate(physicalDevice, device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    vkCheck(vkBindImageMemory(device, image.image, image.memory, 0), "vkBindImageMemory");
    const VkImageAspectFlags aspect =
        isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    image.view = createView(device, image.image, format, aspect);
    image.attachmentView = hasStencil(format)
                               ? createView(device, image.image, format, aspect | VK_IMAGE_ASPECT_STENCIL_BIT)
                               : image.view;
    return image;
}

void destroyImage(VkDevice device, HostImage& image) {
    if (image.attachmentView != image.view)
        vkDestroyImageView(device, image.attachmentView, nullptr);
    vkDestroyImageView(device, image.view, nullptr);
    vkDestroyImage(device, image.image, nullptr);
    vkFreeMemory(device, image.memory, nullptr);
    image = {};
}

HostBuffer createHostBuffer(VkPhysicalDevice physicalDevice, VkDevice device, VkDeviceSize size,
                            VkBufferUsageFlags usage) {
    HostBuffer buffer;
    buffer.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    vkCheck(vkCreateBuffer(device, &info, nullptr, &buffer.buffer), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer.buffer, &req);
    buffer.memory = allocate(physicalDevice, device, req,
                             VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    vkCheck(vkBindBufferMemory(device, buffer.buffer, buffer.memory, 0), "vkBindBufferMemory");
    vkCheck(vkMapMemory(device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped), "vkMapMemory");
    return buffer;
}

void destroyBuffer(VkDevice device, HostBuffer& buffer) {
    if (buffer.memory)
        vkUnmapMemory(device, buffer.memory);
    vkDestroyBuffer(device, buffer.buffer, nullptr);
    vkFreeMemory(device, buffer.memory, nullptr);
    buffer = {};
}

} // namespace glint::host
