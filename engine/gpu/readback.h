#pragma once
// Copies an image to host memory. This is an engine utility for tests, tools and
// samples that runs in its own submission; passes inside a graph never call it.
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;
class Image;

struct HostImage {
    uint32_t width = 0;
    uint32_t height = 0;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t bytesPerTexel = 0;
    std::vector<uint8_t> bytes; // tightly packed rows

    template <class T> const T* texel(uint32_t x, uint32_t y) const {
        return reinterpret_cast<const T*>(bytes.data() +
                                          (static_cast<std::size_t>(y) * width + x) * bytesPerTexel);
    }
};

// The image must be in `layout`, its last use described by (stage, access); it is left in
// the same layout. Reads one mip of layer 0.
HostImage readImage(Context& context, const Image& image, VkImageLayout layout, VkPipelineStageFlags2 stage,
                    VkAccessFlags2 access, uint32_t mip = 0);

} // namespace glint::gpu
