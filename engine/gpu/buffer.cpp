#include "gpu/buffer.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/vk_check.h"

#include <string>

namespace glint::gpu {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory)
    : device_(context.device()), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(device_, &info, nullptr, &buffer_), "vkCreateBuffer");
    try {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, buffer_, &req);
        memory_ = context.allocator().allocate(req.size, req.memoryTypeBits, memory);
        check(vkBindBufferMemory(device_, buffer_, memory_->memory(), 0), "vkBindBufferMemory");
    } catch (...) {
        vkDestroyBuffer(device_, buffer_, nullptr);
        throw;
    }
}

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
               std::shared_ptr<MemoryBlock> block, VkDeviceSize offset)
    : device_(context.device()), size_(size), memory_(std::move(block)) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(device_, &info, nullptr, &buffer_), "vkCreateBuffer");
    const VkResult r = vkBindBufferMemory(device_, buffer_, memory_->memory(), offset);
    if (r != VK_SUCCESS) {
        vkDestroyBuffer(device_, buffer_, nullptr);
        check(r, "vkBindBufferMemory");
    }
}

VkMemoryRequirements Buffer::memoryRequirements(Context& context, VkDeviceSize size,
                                                VkBufferUsageFlags usage) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkDeviceBufferMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
    query.pCreateInfo = &info;
    VkMemoryRequirements2 out{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
    vkGetDeviceBufferMemoryRequirements(context.device(), &query, &out);
    return out.memoryRequirements;
}

Buffer::Buffer(VkDevice device, VkBuffer buffer, VkDeviceSize size)
    : device_(device), buffer_(buffer), size_(size), owning_(false) {}

Buffer::~Buffer() {
    if (owning_)
        vkDestroyBuffer(device_, buffer_, nullptr);
}

void* Buffer::mapped() const {
    if (!memory_ || !memory_->mapped())
        throw Error("buffer of " + std::to_string(size_) +
                    " bytes is GPU-only (or not glint's) and cannot be mapped");
    return memory_->mapped();
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (offset + bytes > size_)
        throw Error("upload of " + std::to_string(bytes) + " bytes at offset " + std::to_string(offset) +
                    " overflows a buffer of " + std::to_string(size_) + " bytes");
    std::memcpy(static_cast<char*>(mapped()) + offset, data, bytes);
}

} // namespace glint::gpu
