#include "gpu/memory.h"

#include "core/error.h"
#include "gpu/vk_check.h"

#include <string>

namespace glint::gpu {

uint32_t chooseMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t typeBits,
                          VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
    uint32_t fallback = UINT32_MAX;
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i)))
            continue;
        const VkMemoryPropertyFlags flags = properties.memoryTypes[i].propertyFlags;
        if ((flags & required) != required)
            continue;
        if ((flags & preferred) == preferred)
            return i;
        if (fallback == UINT32_MAX)
            fallback = i;
    }
    if (fallback != UINT32_MAX)
        return fallback;
    throw Error("no memory type matches type bits 0x" + std::to_string(typeBits) + " with required flags 0x" +
                std::to_string(required));
}

MemoryBlock::MemoryBlock(VkDevice device, VkDeviceSize size, uint32_t memoryType, bool hostVisible)
    : device_(device), size_(size), memoryType_(memoryType) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = memoryType;
    check(vkAllocateMemory(device, &info, nullptr, &memory_),
          "vkAllocateMemory(" + std::to_string(size) + " bytes)");
    if (hostVisible) {
        const VkResult r = vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_);
        if (r != VK_SUCCESS) {
            vkFreeMemory(device, memory_, nullptr);
            check(r, "vkMapMemory");
        }
    }
}

MemoryBlock::~MemoryBlock() {
    if (mapped_)
        vkUnmapMemory(device_, memory_);
    vkFreeMemory(device_, memory_, nullptr);
}

MemoryAllocator::MemoryAllocator(VkPhysicalDevice physicalDevice, VkDevice device) : device_(device) {
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &properties_);
}

uint32_t MemoryAllocator::memoryType(uint32_t typeBits, MemoryUsage usage) const {
    switch (usage) {
    case MemoryUsage::GpuOnly:
        return chooseMemoryType(properties_, typeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    case MemoryUsage::Upload:
        return chooseMemoryType(properties_, typeBits,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                0);
    case MemoryUsage::Readback:
        return chooseMemoryType(properties_, typeBits,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    }
    throw Error("unknown memory usage");
}

std::shared_ptr<MemoryBlock> MemoryAllocator::allocate(VkDeviceSize size, uint32_t typeBits,
                                                       MemoryUsage usage) {
    const uint32_t type = memoryType(typeBits, usage);
    auto counter = allocatedBytes_;
    auto* block = new MemoryBlock(device_, size, type, usage != MemoryUsage::GpuOnly);
    *counter += size;
    return std::shared_ptr<MemoryBlock>(block, [counter, size](MemoryBlock* b) {
        *counter -= size;
        delete b;
    });
}

} // namespace glint::gpu
