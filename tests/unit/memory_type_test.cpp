#include "core/error.h"
#include "gpu/memory.h"

#include <gtest/gtest.h>

using glint::gpu::chooseMemoryType;

namespace {

VkPhysicalDeviceMemoryProperties discreteLike() {
    VkPhysicalDeviceMemoryProperties p{};
    p.memoryTypeCount = 3;
    p.memoryTypes[0].propertyFlags = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    p.memoryTypes[1].propertyFlags =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    p.memoryTypes[2].propertyFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                     VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                     VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    return p;
}

} // namespace

TEST(MemoryType, PrefersFlagsButFallsBackToRequired) {
    const auto p = discreteLike();
    EXPECT_EQ(chooseMemoryType(p, 0b111, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 0u);
    EXPECT_EQ(
        chooseMemoryType(p, 0b111, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT),
        2u);
    EXPECT_EQ(
        chooseMemoryType(p, 0b011, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT),
        1u);
}

TEST(MemoryType, RespectsTypeBits) {
    const auto p = discreteLike();
    EXPECT_EQ(chooseMemoryType(p, 0b100, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), 2u);
    EXPECT_THROW(chooseMemoryType(p, 0b001, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, 0), glint::Error);
}
