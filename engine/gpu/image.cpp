#include "gpu/image.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/debug_name.h"
#include "gpu/format.h"
#include "gpu/vk_check.h"

#include <algorithm>

namespace glint::gpu {

VkImageCreateInfo imageCreateInfo(const ImageDesc& desc) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.arrayLayers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    return info;
}

VkMemoryRequirements Image::memoryRequirements(Context& context, const ImageDesc& desc) {
    const VkImageCreateInfo info = imageCreateInfo(desc);
    VkDeviceImageMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
    query.pCreateInfo = &info;
    VkMemoryRequirements2 out{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
    vkGetDeviceImageMemoryRequirements(context.device(), &query, &out);
    return out.memoryRequirements;
}

Image::Image(Context& context, const ImageDesc& desc) : device_(context.device()), desc_(desc) {
    create(context);
    try {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, image_, &req);
        memory_ = context.allocator().allocate(req.size, req.memoryTypeBits, MemoryUsage::GpuOnly);
        check(vkBindImageMemory(device_, image_, memory_->memory(), 0),
              "vkBindImageMemory(" + desc_.name + ")");
        createViews(context);
    } catch (...) {
        release();
        throw;
    }
}

Image::Image(Context& context, const ImageDesc& desc, std::shared_ptr<MemoryBlock> block, VkDeviceSize offset)
    : device_(context.device()), desc_(desc), memory_(std::move(block)) {
    create(context);
    try {
        check(vkBindImageMemory(device_, image_, memory_->memory(), offset),
              "vkBindImageMemory(" + desc_.name + ")");
        createViews(context);
    } catch (...) {
        release();
        throw;
    }
}

Image::Image(VkDevice device, const ImageDesc& desc, VkImage image, VkImageView view,
             std::vector<VkImageView> mipViews)
    : device_(device), desc_(desc), image_(image), view_(view), mipViews_(std::move(mipViews)),
      owning_(false) {}

Image::~Image() {
    release();
}

void Image::release() {
    if (!owning_)
        return; // the host destroys its own image and views
    for (VkImageView v : mipViews_)
        vkDestroyImageView(device_, v, nullptr);
    mipViews_.clear();
    if (view_)
        vkDestroyImageView(device_, view_, nullptr);
    view_ = VK_NULL_HANDLE;
    if (image_)
        vkDestroyImage(device_, image_, nullptr);
    image_ = VK_NULL_HANDLE;
}

void Image::create(Context& context) {
    const VkImageCreateInfo info = imageCreateInfo(desc_);
    check(vkCreateImage(device_, &info, nullptr, &image_), "vkCreateImage(" + desc_.name + ")");
    setDebugName(context, VK_OBJECT_TYPE_IMAGE, reinterpret_cast<uint64_t>(image_), desc_.name);
}

void Image::createViews(Context& context) {
    constexpr VkImageUsageFlags viewUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                            VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (!(desc_.usage & viewUsage))
        return; // transfer-only images cannot have views
    auto makeView = [&](uint32_t baseMip, uint32_t mipCount) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = image_;
        info.viewType = desc_.arrayLayers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
        info.format = desc_.format;
        // Views of a depth/stencil image see depth only: that is what shaders sample and
        // what a depth attachment needs (barriers still cover both aspects).
        const VkImageAspectFlags aspect = isDepthFormat(desc_.format)
                                              ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT)
                                              : aspectFlags(desc_.format);
        info.subresourceRange = {aspect, baseMip, mipCount, 0, desc_.arrayLayers};
        VkImageView view;
        check(vkCreateImageView(device_, &info, nullptr, &view), "vkCreateImageView(" + desc_.name + ")");
        setDebugName(context, VK_OBJECT_TYPE_IMAGE_VIEW, reinterpret_cast<uint64_t>(view), desc_.name);
        return view;
    };
    view_ = makeView(0, desc_.mipLevels);
    // A single-mip image's only mip view is its full view (see mipView()).
    if (desc_.mipLevels > 1)
        for (uint32_t mip = 0; mip < desc_.mipLevels; ++mip)
            mipViews_.push_back(makeView(mip, 1));
}

VkImageView Image::mipView(uint32_t mip) const {
    if (desc_.mipLevels == 1 && mip == 0)
        return view_;
    if (mip >= mipViews_.size())
        throw Error("image '" + desc_.name + "' has no view of mip " + std::to_string(mip));
    return mipViews_[mip];
}

VkExtent2D Image::mipExtent(uint32_t mip) const {
    return {std::max(1u, desc_.width >> mip), std::max(1u, desc_.height >> mip)};
}

VkImageSubresourceRange Image::fullRange() const {
    return {aspectFlags(desc_.format), 0, desc_.mipLevels, 0, desc_.arrayLayers};
}

} // namespace glint::gpu
