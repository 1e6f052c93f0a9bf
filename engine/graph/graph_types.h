#pragma once
// The vocabulary of the render graph: plain data, no Vulkan calls. Vulkan enums and flag
// types appear only as values (formats, layouts, stage masks) so the compiler's output
// can be recorded directly, and unit-tested without a device.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vulkan/vulkan.h>

namespace glint::graph {

using ResourceId = uint32_t;
using PassId = uint32_t;
constexpr uint32_t kInvalidId = std::numeric_limits<uint32_t>::max();
constexpr uint32_t kAllMips = std::numeric_limits<uint32_t>::max();

enum class ResourceKind { Texture, Buffer };
enum class PassKind { Graphics, Compute, Transfer };

// How a pass uses a resource. Usage flags, pipeline stages, access masks and image
// layouts are all derived from this; nobody passes them by hand.
enum class Access : uint8_t {
    SampledRead,      // texture sampled in a shader
    StorageRead,      // storage image / storage buffer, read
    StorageWrite,     // storage image / storage buffer, write
    StorageReadWrite, // both
    ColorAttachment,  // color attachment write (loads earlier content if there is any)
    DepthAttachment,  // depth test and write
    DepthRead,        // depth test without write (read-only depth attachment)
    TransferSrc,
    TransferDst,
    UniformRead,  // buffer
    VertexRead,   // buffer
    IndexRead,    // buffer
    IndirectRead, // buffer
};

// Inline: the compiler asks for every access of every frame.
inline bool isWrite(Access a) {
    return a == Access::StorageWrite || a == Access::StorageReadWrite || a == Access::ColorAttachment ||
           a == Access::DepthAttachment || a == Access::TransferDst;
}
inline bool isAttachment(Access a) {
    return a == Access::ColorAttachment || a == Access::DepthAttachment || a == Access::DepthRead;
}
const char* accessName(Access access);

// Texture extent: absolute, or a fraction of the graph's output size (Granite-style).
struct TextureSize {
    enum class Mode { Absolute, OutputRelative } mode = Mode::OutputRelative;
    uint32_t width = 0;
    uint32_t height = 0;
    float scaleX = 1.0f;
    float scaleY = 1.0f;

    static TextureSize absolute(uint32_t w, uint32_t h) { return {Mode::Absolute, w, h, 1.0f, 1.0f}; }
    static TextureSize relative(float sx = 1.0f, float sy = 1.0f) {
        return {Mode::OutputRelative, 0, 0, sx, sy};
    }
};

struct TextureDesc {
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    TextureSize size = TextureSize::relative();
    uint32_t mipLevels = 1; // kAllMips: the full chain down to 1x1
    uint32_t layers = 1;
};

struct BufferDesc {
    VkDeviceSize size = 0;
};

struct SubresourceRange {
    uint32_t baseMip = 0;
    uint32_t mipCount = kAllMips;
    static SubresourceRange mip(uint32_t level) { return {level, 1}; }
};

// The state an imported resource arrives in and must be left in at the end of the graph.
struct ImportedState {
    VkImageLayout initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 initialStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 initialAccess = VK_ACCESS_2_NONE;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_UNDEFINED; // UNDEFINED: leave in its last layout
    VkPipelineStageFlags2 finalStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkAccessFlags2 finalAccess = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    bool hasContent = true; // false: its first reader is an error, first write may discard

    // Common cases.
    // An image the graph fills and leaves ready to be copied out (readback, PNG).
    static ImportedState leftForTransferRead();
    // A buffer the host wrote before the frame (uniforms).
    static ImportedState hostWritten();
    // A buffer the host reads after the frame (statistics, readback).
    static ImportedState readByHost();
};

struct ClearValue {
    float color[4] = {0, 0, 0, 0};
    float depth = 1.0f;
    static ClearValue rgba(float r, float g, float b, float a) { return {{r, g, b, a}, 1.0f}; }
    static ClearValue depthValue(float d) { return {{0, 0, 0, 0}, d}; }
    bool operator==(const ClearValue&) const = default;
};

struct Extent {
    uint32_t width = 0;
    uint32_t height = 0;
    bool operator==(const Extent&) const = default;
};

} // namespace glint::graph
