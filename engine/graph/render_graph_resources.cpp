// Declaring resources: created, imported by shape or with glint's wrappers, and history
// pairs (render_graph_import.cpp imports a host's raw Vulkan objects). Each reuses the
// declaration last frame had at its index in place.
#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/compiler.h"
#include "graph/declared_names.h"
#include "graph/detail/declaration_checks.h"
#include "graph/render_graph.h"

#include <limits>

namespace glint::graph {
namespace {

using detail::assignName;
using detail::loadBytes;

// Every field but the name back to ResourceDecl's defaults (the name is assigned apart).
void resetAllButName(ResourceDecl& d) {
    static_assert(sizeof(ResourceDecl) == 176, "a new ResourceDecl field must be reset here too");
    d.kind = ResourceKind::Texture;
    d.texture = {};
    d.buffer = {};
    d.imported = false;
    d.importedState = {};
    d.importedExtent = {};
    d.importedMips = 1;
    d.importedImageUsage = 0;
    d.historyOf = kInvalidId;
    d.hasHistory = false;
    d.historyLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
}

} // namespace

void RenderGraph::tooManyResources(std::string_view name) {
    throw GraphError("render graph: too many resources (at '" + std::string(name) + "')");
}

ResourceDecl& RenderGraph::appendResource() {
    checkedTexture_.push_back(0);
    if (spareResources_.empty())
        return desc_.resources.emplace_back();
    ResourceDecl& d = desc_.resources.emplace_back(std::move(spareResources_.back()));
    spareResources_.pop_back();
    return d;
}

// Inline in each kind of declaration, so that the defaults a caller overwrites at once are
// never stored.
[[gnu::always_inline]] inline ResourceDecl& RenderGraph::addResource(std::string_view name,
                                                                     ResourceKind kind) {
    if (resourceCount_ >= kInvalidId) [[unlikely]]
        tooManyResources(name);
    ResourceDecl& d = desc_.resources.begin() + resourceCount_ < desc_.resources.end()
                          ? desc_.resources[resourceCount_]
                          : appendResource();
    assignName(d.name, name);
    resetAllButName(d);
    checkedTexture_[resourceCount_] = 0;
    d.kind = kind;
    states_.push_back(
        {0, kind == ResourceKind::Texture ? ResourceState::kTextureWithMip : ResourceState::kBuffer});
    ++resourceCount_;
    return d;
}

RenderGraph::ImportedObjects& RenderGraph::importedObjects(ResourceId id) {
    if (imports_.size() <= id)
        imports_.resize(std::size_t(id) + 1); // within last frame's capacity
    return imports_[id];
}

bool RenderGraph::plainlyValid(const TextureDesc& desc) const {
    const auto format = static_cast<uint32_t>(desc.format);
    if (format >= 256 || (knownFormats_[format / 64] >> (format % 64) & 1u) == 0)
        return false;
    // One mip or the whole chain fits every extent; other counts are checked in full.
    if (desc.layers - 1 >= kMaxDeclaredTextureLayers || (desc.mipLevels != 1 && desc.mipLevels != kAllMips))
        return false;
    const TextureSize& s = desc.size;
    if (s.mode == TextureSize::Mode::Absolute)
        return s.width - 1 < kMaxDeclaredTextureDimension && s.height - 1 < kMaxDeclaredTextureDimension;
    if (s.mode != TextureSize::Mode::OutputRelative)
        return false;
    // What checkScale accepts: finite and positive (NaN fails every compare), at most the
    // maximum dimension once applied to the output.
    auto scaleOk = [](float scale, uint32_t output) {
        return scale > 0.0f && scale <= std::numeric_limits<float>::max() &&
               static_cast<double>(output) * static_cast<double>(scale) <= kMaxDeclaredTextureDimension;
    };
    return scaleOk(s.scaleX, desc_.outputExtent.width) && scaleOk(s.scaleY, desc_.outputExtent.height);
}

inline void RenderGraph::checkTexture(std::string_view name, const TextureDesc& desc) {
    if (checkedBefore(desc) || plainlyValid(desc))
        return;
    checkTextureDecl(name, desc, desc_.outputExtent);
    // It passed, so its format is one formatInfo knows.
    const auto format = static_cast<uint32_t>(desc.format);
    if (format < 256)
        knownFormats_[format / 64] |= uint64_t(1) << (format % 64);
}

TextureHandle RenderGraph::createTextureSlow(std::string_view name, const TextureDesc& desc) {
    checkTexture(name, desc);
    addResource(name, ResourceKind::Texture).texture = desc;
    checkedTexture_[lastResource()] = 1;
    // Everything else has a mip: checkTextureDecl rejects 0 mips unless the output is empty.
    states_.back() = textureState(desc.mipLevels);
    return {lastResource(), 0};
}

BufferHandle RenderGraph::createBuffer(std::string_view name, const BufferDesc& desc) {
    checkBufferDecl(name, desc);
    addResource(name, ResourceKind::Buffer).buffer = desc;
    return {lastResource(), 0};
}

TextureHandle RenderGraph::importTexture(std::string_view name, VkFormat format, Extent extent, uint32_t mips,
                                         const ImportedState& state) {
    checkImportedTextureShape(name, format, extent, mips, 1);
    ResourceDecl& d = addResource(name, ResourceKind::Texture);
    d.texture.format = format;
    d.texture.size = TextureSize::absolute(extent.width, extent.height);
    d.texture.mipLevels = mips;
    d.imported = true;
    d.importedState = state;
    d.importedExtent = extent;
    d.importedMips = mips;
    return {lastResource(), 0};
}

TextureHandle RenderGraph::importTexture(std::string_view name, gpu::Image& image,
                                         const ImportedState& state) {
    const gpu::ImageDesc& i = image.desc();
    checkImportedTextureShape(name, i.format, {i.width, i.height}, i.mipLevels, i.arrayLayers);
    const TextureHandle handle = importTexture(name, i.format, {i.width, i.height}, i.mipLevels, state);
    desc_.resources[handle.id].texture.layers = i.arrayLayers;
    desc_.resources[handle.id].importedImageUsage = i.usage;
    importedObjects(handle.id).image = &image;
    return handle;
}

BufferHandle RenderGraph::importBuffer(std::string_view name, gpu::Buffer& buffer,
                                       const ImportedState& state) {
    checkBufferDecl(name, {buffer.size()});
    ResourceDecl& d = addResource(name, ResourceKind::Buffer);
    d.buffer.size = buffer.size();
    d.imported = true;
    d.importedState = state;
    const ResourceId id = lastResource();
    importedObjects(id).buffer = &buffer;
    return {id, 0};
}

HistoryTexture RenderGraph::createHistoryTexture(std::string_view name, const TextureDesc& desc,
                                                 VkImageLayout historyLayout) {
    checkTexture(name, desc);
    ResourceDecl& current = addResource(name, ResourceKind::Texture);
    current.texture = desc;
    current.hasHistory = true;
    current.historyLayout = historyLayout;
    const ResourceId currentId = lastResource();
    ResourceDecl& previous = addResource(name, ResourceKind::Texture);
    previous.name.append("@previous");
    previous.texture = desc;
    previous.historyOf = currentId;
    states_[currentId] = states_.back() = textureState(desc.mipLevels);
    return {{currentId, 0}, {lastResource(), 0}};
}

} // namespace glint::graph
