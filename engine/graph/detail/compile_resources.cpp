// Phase 1, first step: per resource, its extent and mips as created, its format's facts,
// the accesses its kind and format allow (validate()'s access loop tests one bit per
// access) and the checks of the resource declarations themselves.
#include "gpu/format.h"
#include "graph/detail/compile_phases.h"
#include "graph/detail/texture_scale.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace glint::graph::detail {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

const gpu::FormatInfo* knownFormat(VkFormat format) {
    try {
        return &gpu::formatInfo(format);
    } catch (const Error&) {
        return nullptr;
    }
}

// The accesses checkAccessAgainstFormat() lets through for a texture of this format
// (none for an unknown format: its first access reports it).
uint16_t textureAccesses(const gpu::FormatInfo* info) {
    if (info == nullptr)
        return 0;
    uint16_t allowed =
        bit(Access::SampledRead) | bit(Access::TransferSrc) | bit(Access::TransferDst) | kOtherAccess;
    if (info->depth)
        allowed |= bit(Access::DepthAttachment) | bit(Access::DepthRead);
    else {
        allowed |= bit(Access::ColorAttachment);
        if (info->storageCapable)
            allowed |= kStorageAccesses;
    }
    return allowed;
}

// textureExtent(), with the relative case inline.
Extent extentOf(const GraphDesc& desc, const ResourceDecl& r) {
    const TextureSize& s = r.texture.size;
    if (r.imported || s.mode != TextureSize::Mode::OutputRelative)
        return textureExtent(desc, r);
    return {scaledDimension(desc.outputExtent.width, s.scaleX),
            scaledDimension(desc.outputExtent.height, s.scaleY)};
}

// The class table hashes and compares a description whole, bitwise, as four words.
static_assert(sizeof(TextureDesc) == 32); // eight 4-byte fields, no padding

std::size_t classHash(const TextureDesc& t) {
    uint64_t words[4];
    std::memcpy(words, &t, sizeof words);
    uint64_t h = 0;
    for (const uint64_t w : words)
        h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
}

// The class of a plain texture's description (Workspace::resourceClass): 1 + its index in
// ws.textureClasses, added if new; 0 when 65535 classes exist (such a resource is then
// recomputed every frame). Only resources that changed come here.
uint16_t textureClass(Workspace& ws, const TextureDesc& t) {
    std::vector<TextureDesc>& classes = ws.textureClasses;
    std::vector<uint16_t>& slots = ws.classSlots;
    if (slots.size() < 2 * (classes.size() + 1)) { // grow: at most half full
        slots.assign(std::max<std::size_t>(64, 2 * slots.size()), 0);
        for (std::size_t c = 0; c < classes.size(); ++c) {
            std::size_t i = classHash(classes[c]) & (slots.size() - 1);
            while (slots[i] != 0)
                i = (i + 1) & (slots.size() - 1);
            slots[i] = static_cast<uint16_t>(c + 1);
        }
    }
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = classHash(t) & mask;; i = (i + 1) & mask) {
        const uint16_t c = slots[i];
        if (c == 0) {
            if (classes.size() >= UINT16_MAX)
                return 0;
            classes.push_back(t);
            slots[i] = static_cast<uint16_t>(classes.size());
            return slots[i];
        }
        if (std::memcmp(&classes[c - 1], &t, sizeof(TextureDesc)) == 0)
            return c;
    }
}

} // namespace

void indexResources(const GraphDesc& desc, Workspace& ws) {
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    // A resource whose mips change (or a new count) needs a new slot layout; cleared before
    // anything is written, so a frame that throws half way cannot leave a stale layout valid.
    if (index.mips.size() != resourceCount)
        ws.layoutValid = false;
    // Every entry is written below or left as the key says it is: resize, no fill. Raw
    // pointers: the byte stores could alias the vectors otherwise, and every store would
    // reload their data.
    index.extents.resize(resourceCount);
    index.mips.resize(resourceCount);
    ws.facts.resize(resourceCount);
    ws.formats.resize(resourceCount);
    ws.targets.resize(resourceCount);
    ws.importUsage.resize(resourceCount);
    ws.resourceFlags.resize(resourceCount);
    ws.resourceClass.resize(resourceCount); // new entries: 0, no class
    // A relative extent depends on the output extent: a new one starts the classes over.
    if (!ws.classesValid || !(ws.keyExtent == desc.outputExtent)) {
        ws.keyExtent = desc.outputExtent;
        ws.classesValid = true;
        ws.textureClasses.clear();
        std::fill(ws.classSlots.begin(), ws.classSlots.end(), uint16_t{0});
        std::fill(ws.resourceClass.begin(), ws.resourceClass.end(), uint16_t{0});
    }
    // A resource left in place keeps its facts; only the output marks of the last validate()
    // differ from what this loop would write.
    for (const ResourceId r : ws.marked)
        if (r < resourceCount)
            ws.facts[r].output = false;
    ws.marked.clear();
    Extent* const extents = index.extents.data();
    uint32_t* const mips = index.mips.data();
    ResourceFacts* const facts = ws.facts.data();
    const gpu::FormatInfo** const formatInfos = ws.formats.data();
    Workspace::AccessTarget* const targets = ws.targets.data();
    VkImageUsageFlags* const importUsage = ws.importUsage.data();
    uint8_t* const resourceFlags = ws.resourceFlags.data();
    uint16_t* const classOf = ws.resourceClass.data();
    const TextureDesc* classes = ws.textureClasses.data(); // again after textureClass() adds one
    // Frames use a few formats and sizes over and over: tiny caches instead of a lookup and
    // two roundings per texture (keyed by the value, so a miss only costs the lookup).
    struct FormatSlot {
        VkFormat format;
        const gpu::FormatInfo* info;
        bool valid;
    } formats[8] = {};
    struct SizeSlot {
        float x, y;
        Extent extent;
        bool valid;
    } sizes[4] = {};
    std::size_t histories = 0;
    bool undefinedImport = false;
    for (ResourceId r = 0; r < resourceCount; ++r) {
        const ResourceDecl& res = desc.resources[r];
        const bool texture = res.kind == ResourceKind::Texture;
        // A plain transient texture's entries depend on its TextureDesc and the output
        // extent only: equal to its class, they are what this loop wrote for it before (and
        // its checks passed then). Bitwise & keeps the test one branch.
        const bool plain = texture & !res.imported & (res.historyOf == kInvalidId) & !res.hasHistory;
        if (plain && classOf[r] != 0 &&
            std::memcmp(&classes[classOf[r] - 1], &res.texture, sizeof(TextureDesc)) == 0)
            continue;
        classOf[r] = 0; // until this resource's checks pass
        Extent extent{};
        uint32_t mipCount = 1;
        const gpu::FormatInfo* info = nullptr;
        uint16_t allowedHere = kBufferAccesses;
        VkImageUsageFlags usage = 0;
        if (texture) {
            // A history pair swaps its two images every frame, so both take the shape of `current`.
            const ResourceDecl& shape = res.historyOf < resourceCount ? desc.resources[res.historyOf] : res;
            const TextureSize& size = shape.texture.size;
            if (!shape.imported && size.mode == TextureSize::Mode::OutputRelative) {
                // The exponent's low bits: 1, 0.5 and 0.25 take different slots.
                SizeSlot& cached = sizes[(std::bit_cast<uint32_t>(size.scaleX) >> 23) & 3];
                if (!cached.valid ||
                    std::bit_cast<uint32_t>(cached.x) != std::bit_cast<uint32_t>(size.scaleX) ||
                    std::bit_cast<uint32_t>(cached.y) != std::bit_cast<uint32_t>(size.scaleY))
                    cached = {size.scaleX, size.scaleY, extentOf(desc, shape), true};
                extent = cached.extent;
            } else
                extent = extentOf(desc, shape);
            // textureMips(shape, extent), inline.
            mipCount = shape.imported ? shape.importedMips
                       : shape.texture.mipLevels != kAllMips
                           ? shape.texture.mipLevels
                           : static_cast<uint32_t>(std::bit_width(std::max(extent.width, extent.height)));
            FormatSlot& format = formats[static_cast<uint32_t>(res.texture.format) & 7];
            if (!format.valid || format.format != res.texture.format)
                format = {res.texture.format, knownFormat(res.texture.format), true};
            info = format.info;
            allowedHere = textureAccesses(info);
            if (res.imported)
                usage = res.importedImageUsage;
        } else if (res.kind != ResourceKind::Buffer) // a hand-built kind: what validFor() allows it
            allowedHere =
                kStorageAccesses | bit(Access::TransferSrc) | bit(Access::TransferDst) | kOtherAccess;
        if (mips[r] != mipCount) // before the stores and any throw below
            ws.layoutValid = false;
        extents[r] = extent;
        mips[r] = mipCount;
        formatInfos[r] = info;
        importUsage[r] = usage;
        if (res.historyOf != kInvalidId &&
            (res.historyOf >= resourceCount || desc.resources[res.historyOf].kind != ResourceKind::Texture))
            fail(resourceLabel(desc, r) + ": history of an unknown or non-texture resource");
        if (res.kind == ResourceKind::Buffer && res.buffer.size == 0 && !res.imported)
            fail(resourceLabel(desc, r) + ": buffer of size 0");
        if (texture && !res.imported && (extent.width == 0 || extent.height == 0))
            fail(resourceLabel(desc, r) + ": texture extent is 0");
        histories += res.hasHistory;
        undefinedImport |= texture && res.imported && res.importedState.hasContent &&
                           res.importedState.initialLayout == VK_IMAGE_LAYOUT_UNDEFINED;
        const bool isHistory = res.historyOf != kInvalidId;
        const bool initial =
            (res.imported && res.importedState.hasContent) || isHistory; // hasInitialContent()
        facts[r] = {res.kind, res.imported, res.hasHistory, isHistory, initial, false};
        resourceFlags[r] = static_cast<uint8_t>(
            (texture ? kResourceTexture : 0) | (initial ? kResourceInitialContent : 0) |
            (res.imported || res.hasHistory ? kResourceRoot : 0) | (usage != 0 ? kResourceUsageLimited : 0));
        targets[r].mips = mipCount;
        targets[r].allowed = allowedHere;
        targets[r].flags = resourceFlags[r];
        if (plain) {
            classOf[r] = textureClass(ws, res.texture);
            classes = ws.textureClasses.data();
        }
    }
    ws.histories = histories;
    ws.undefinedImport = undefinedImport;
}

} // namespace glint::graph::detail
