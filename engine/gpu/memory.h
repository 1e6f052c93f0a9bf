#pragma once
// Device memory with explicit memory-type selection. Debian 12 ships no
// VulkanMemoryAllocator, so glint has a small allocator of its own. Its unit is the
// MemoryBlock: one VkDeviceMemory into which resources are placed at offsets. A plain
// resource gets a block of its own; the render graph places several transient images
// in one block at offsets its memory plan chose (aliasing).
#include <cstdint>
#include <memory>
#include <vulkan/vulkan.h>

namespace glint::gpu {

enum class MemoryUsage {
    GpuOnly,  // device-local, never mapped
    Upload,   // host-visible, coherent; CPU writes, GPU reads
    Readback, // host-visible, cached if possible; GPU writes, CPU reads
};

// Pure: the first memory type allowed by typeBits that has every required flag,
// preferring one that also has the preferred flags. Throws glint::Error if none.
uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t typeBits,
                          VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred);

class MemoryBlock {
public:
    MemoryBlock(VkDevice device, VkDeviceSize size, uint32_t memoryType, bool hostVisible);
    ~MemoryBlock();
    MemoryBlock(const MemoryBlock&) = delete;
    MemoryBlock& operator=(const MemoryBlock&) = delete;

    VkDeviceMemory memory() const { return memory_; }
    VkDeviceSize size() const { return size_; }
    uint32_t memoryType() const { return memoryType_; }
    // Persistently mapped pointer for host-visible blocks, else nullptr.
    void* mapped() const { return mapped_; }

private:
    VkDevice device_;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_;
    uint32_t memoryType_;
    void* mapped_ = nullptr;
};

class MemoryAllocator {
public:
    MemoryAllocator(VkPhysicalDevice physicalDevice, VkDevice device);

    uint32_t memoryType(uint32_t typeBits, MemoryUsage usage) const;
    std::shared_ptr<MemoryBlock> allocate(VkDeviceSize size, uint32_t typeBits, MemoryUsage usage);
    // Live bytes allocated through this allocator (for memory reports and leak tests).
    VkDeviceSize allocatedBytes() const { return *allocatedBytes_; }

private:
    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::shared_ptr<VkDeviceSize> allocatedBytes_ = std::make_shared<VkDeviceSize>(0);
};

} // namespace glint::gpu
