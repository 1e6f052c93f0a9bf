#pragma once
#include "gpu/memory.h"

#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;

struct ImageDesc {
    std::string name; // shown in validation messages and graph exports
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t mipLevels = 1;
    uint32_t arrayLayers = 1;
    VkImageUsageFlags usage = 0;
};

// A 2D image with a view of all mips and one view per mip (storage writes address a
// single mip). It either owns its memory or is placed in a shared block at an offset.
class Image {
public:
    Image(Context& context, const ImageDesc& desc);
    Image(Context& context, const ImageDesc& desc, std::shared_ptr<MemoryBlock> block, VkDeviceSize offset);
    // Wraps an image someone else owns (a host renderer's): nothing is created or destroyed.
    // `mipViews` holds one single-mip view per mip when the image has several mips (passes
    // that write one mip need them); empty for a single-mip image.
    Image(VkDevice device, const ImageDesc& desc, VkImage image, VkImageView view,
          std::vector<VkImageView> mipViews = {});
    ~Image();
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    static VkMemoryRequirements memoryRequirements(Context& context, const ImageDesc& desc);

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageView mipView(uint32_t mip) const;
    const ImageDesc& desc() const { return desc_; }
    VkExtent2D extent() const { return {desc_.width, desc_.height}; }
    VkExtent2D mipExtent(uint32_t mip) const;
    VkImageSubresourceRange fullRange() const;

private:
    void create(Context& context);
    void createViews(Context& context);
    void release();

    VkDevice device_;
    ImageDesc desc_;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    std::vector<VkImageView> mipViews_;
    std::shared_ptr<MemoryBlock> memory_;
    bool owning_ = true;
};

VkImageCreateInfo imageCreateInfo(const ImageDesc& desc);

} // namespace glint::gpu
