#include "graph/detail/declaration_checks.h"

#include "gpu/format.h"
#include "graph/compiler.h"
#include "graph/detail/texture_scale.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace glint::graph {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

std::string label(std::string_view name) {
    return "resource '" + std::string(name) + "'";
}

void checkFormat(std::string_view name, VkFormat format) {
    try {
        (void)gpu::formatInfo(format);
    } catch (const Error& e) {
        fail(label(name) + ": " + e.what());
    }
}

void checkExtent(std::string_view name, Extent e) {
    if (e.width == 0 || e.height == 0)
        fail(label(name) + ": texture extent " + std::to_string(e.width) + "x" + std::to_string(e.height) +
             " is empty");
    if (e.width > kMaxDeclaredTextureDimension || e.height > kMaxDeclaredTextureDimension)
        fail(label(name) + ": texture extent " + std::to_string(e.width) + "x" + std::to_string(e.height) +
             " exceeds " + std::to_string(kMaxDeclaredTextureDimension) + " per side");
}

void checkMipsAndLayers(std::string_view name, Extent e, uint32_t mips, uint32_t layers) {
    if (layers == 0)
        fail(label(name) + ": texture with 0 array layers");
    if (layers > kMaxDeclaredTextureLayers)
        fail(label(name) + ": " + std::to_string(layers) + " array layers exceed " +
             std::to_string(kMaxDeclaredTextureLayers));
    if (mips == 0)
        fail(label(name) + ": texture with 0 mip levels");
    const auto chain = static_cast<uint32_t>(std::bit_width(std::max(e.width, e.height)));
    if (mips != kAllMips && mips > chain)
        fail(label(name) + ": " + std::to_string(mips) + " mip levels, but a " + std::to_string(e.width) +
             "x" + std::to_string(e.height) + " texture has only " + std::to_string(chain));
}

void checkScale(std::string_view name, const char* axis, float scale, uint32_t output) {
    if (!std::isfinite(scale) || scale <= 0.0f)
        fail(label(name) + ": relative size " + axis + " scale " + std::to_string(scale) +
             " must be finite and positive");
    // Compared in double before any conversion: a float-to-int cast out of range is UB.
    if (static_cast<double>(output) * static_cast<double>(scale) > kMaxDeclaredTextureDimension)
        fail(label(name) + ": relative size " + axis + " scale " + std::to_string(scale) + " of the " +
             std::to_string(output) + "-texel output exceeds " +
             std::to_string(kMaxDeclaredTextureDimension) + " texels");
}

} // namespace

void checkTextureDecl(std::string_view name, const TextureDesc& desc, Extent outputExtent) {
    checkFormat(name, desc.format);
    const TextureSize& s = desc.size;
    if (s.mode == TextureSize::Mode::OutputRelative) {
        checkScale(name, "x", s.scaleX, outputExtent.width);
        checkScale(name, "y", s.scaleY, outputExtent.height);
        if (outputExtent.width == 0 || outputExtent.height == 0)
            return; // the compiler reports the empty output extent itself
        const Extent e{detail::scaledDimension(outputExtent.width, s.scaleX),
                       detail::scaledDimension(outputExtent.height, s.scaleY)};
        checkMipsAndLayers(name, e, desc.mipLevels, desc.layers);
        return;
    }
    if (s.mode != TextureSize::Mode::Absolute)
        fail(label(name) + ": unknown texture size mode");
    const Extent e{s.width, s.height};
    checkExtent(name, e);
    checkMipsAndLayers(name, e, desc.mipLevels, desc.layers);
}

void checkImportedTextureShape(std::string_view name, VkFormat format, Extent extent, uint32_t mips,
                               uint32_t layers) {
    checkFormat(name, format);
    checkExtent(name, extent);
    if (mips == kAllMips)
        fail(label(name) + ": an imported texture must state its mip count");
    checkMipsAndLayers(name, extent, mips, layers);
}

void checkBufferDecl(std::string_view name, const BufferDesc& desc) {
    if (desc.size == 0)
        fail(label(name) + ": buffer of size 0");
    // Leaves room for alignment in the memory plan's sums without wrapping.
    constexpr VkDeviceSize kMax = VkDeviceSize(1) << 48;
    if (desc.size > kMax)
        fail(label(name) + ": buffer size " + std::to_string(desc.size) + " exceeds " + std::to_string(kMax) +
             " bytes");
}

void checkMipRange(const std::string& where, SubresourceRange range, uint32_t mips) {
    if (range.mipCount == 0)
        fail(where + ": empty mip range (mipCount 0)");
    if (range.baseMip >= mips)
        fail(where + ": mip range starts at " + std::to_string(range.baseMip) + " but it has " +
             std::to_string(mips) + " mip level(s)");
    // Compared as a difference so base + count cannot wrap around to a small value.
    if (range.mipCount != kAllMips && range.mipCount > mips - range.baseMip)
        fail(where + ": mip range " + std::to_string(range.baseMip) + " + " + std::to_string(range.mipCount) +
             " exceeds its " + std::to_string(mips) + " mip level(s)");
}

bool validMipRange(SubresourceRange range, uint32_t mips) {
    return range.mipCount != 0 && range.baseMip < mips &&
           (range.mipCount == kAllMips || range.mipCount <= mips - range.baseMip);
}

VkDeviceSize checkedAdd(VkDeviceSize a, VkDeviceSize b, const std::string& what) {
    if (b > std::numeric_limits<VkDeviceSize>::max() - a)
        fail(what + ": size overflows 64 bits");
    return a + b;
}

VkDeviceSize checkedAlignUp(VkDeviceSize value, VkDeviceSize alignment, const std::string& what) {
    if (alignment <= 1)
        return value;
    return checkedAdd(value, alignment - 1, what) / alignment * alignment;
}

} // namespace glint::graph
