#pragma once
// Checks on what a user declares, run by RenderGraph at the moment of declaration so a
// bad description fails where it was written, naming the resource (and pass), before the
// compiler or any Vulkan call sees it. Plain data: no device needed.
#include "graph/graph_desc.h"

#include <string>
#include <string_view>

namespace glint::graph {

// No Vulkan device reports a 2D image dimension or layer count above this; larger values
// are caller bugs (a wrapped subtraction, an uninitialised field), not hardware limits.
// The executor checks the real device limits before it creates anything.
constexpr uint32_t kMaxDeclaredTextureDimension = 1u << 16;
constexpr uint32_t kMaxDeclaredTextureLayers = 1u << 16;

// Throws GraphError naming `name` if the texture cannot exist: zero or absurd size,
// non-finite or non-positive relative scale, zero layers or mips, more mips than the
// extent has levels, an unknown format.
void checkTextureDecl(std::string_view name, const TextureDesc& desc, Extent outputExtent);
// An import by shape: extent and mips as for created textures.
void checkImportedTextureShape(std::string_view name, VkFormat format, Extent extent, uint32_t mips,
                               uint32_t layers);
void checkBufferDecl(std::string_view name, const BufferDesc& desc);

// A mip range against a texture with `mips` levels: mipCount 0, a range that wraps
// (base + count overflows) or one past the last level is rejected. `where` names the pass
// and resource.
void checkMipRange(const std::string& where, SubresourceRange range, uint32_t mips);
// The same test without building a message (declarations run every frame).
bool validMipRange(SubresourceRange range, uint32_t mips);

// a + b, or GraphError naming `what` when the sum does not fit 64 bits.
VkDeviceSize checkedAdd(VkDeviceSize a, VkDeviceSize b, const std::string& what);
// `value` rounded up to a multiple of `alignment`, or GraphError naming `what`.
VkDeviceSize checkedAlignUp(VkDeviceSize value, VkDeviceSize alignment, const std::string& what);

} // namespace glint::graph
