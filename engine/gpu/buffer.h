#pragma once
#include "gpu/memory.h"

#include <cstring>
#include <memory>
#include <span>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;

class Buffer {
public:
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory);
    // Placed in a shared block at an offset (render graph aliasing); GPU-only.
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, std::shared_ptr<MemoryBlock> block,
           VkDeviceSize offset);
    // Wraps a buffer someone else owns (a host renderer's): nothing is created or destroyed.
    Buffer(VkDevice device, VkBuffer buffer, VkDeviceSize size);
    static VkMemoryRequirements memoryRequirements(Context& context, VkDeviceSize size,
                                                   VkBufferUsageFlags usage);
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    // Host pointer for Upload/Readback buffers; throws for GpuOnly ones.
    void* mapped() const;
    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    template <class T> void upload(std::span<const T> values) { upload(values.data(), values.size_bytes()); }

private:
    VkDevice device_;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceSize size_;
    std::shared_ptr<MemoryBlock> memory_;
    bool owning_ = true;
};

} // namespace glint::gpu
