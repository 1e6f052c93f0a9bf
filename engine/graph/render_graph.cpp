#include "graph/render_graph.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/compiler.h"
#include "graph/detail/access_info.h"
#include "graph/detail/declaration_checks.h"

#include <algorithm>
#include <limits>

namespace glint::graph {
namespace {

const char* kindName(ResourceKind kind) {
    return kind == ResourceKind::Texture ? "texture" : "buffer";
}

} // namespace

// Every handle is checked against this graph when it is declared: an id or version this
// graph never produced (a handle from another graph, a default-constructed one, a corrupted
// version) would otherwise reach the compiler's per-version tables.
uint32_t PassBuilder::declare(ResourceKind kind, ResourceId id, uint32_t version, Access access,
                              SubresourceRange range, std::optional<ClearValue> clear) {
    const GraphDesc& desc = graph_.desc();
    // Messages are built only on failure: this runs for every access of every frame.
    auto pass = [&] { return "pass '" + staged_.name + "' " + accessName(access); };
    auto fail = [&](const std::string& message) { throw GraphError("render graph: " + message); };
    if (id == kInvalidId || id >= desc.resources.size())
        fail(pass() + " uses a " + kindName(kind) + " handle this graph did not create (resource id " +
             (id == kInvalidId ? std::string("invalid") : std::to_string(id)) + ")");
    const ResourceDecl& r = desc.resources[id];
    auto where = [&] { return pass() + " of resource '" + r.name + "'"; };
    if (r.kind != kind)
        fail(where() + ": a " + kindName(r.kind) + " used through a " + kindName(kind) + " handle");
    if (!validFor(access, kind))
        fail(where() + ": access is not valid for a " + kindName(kind));
    const uint32_t latest = std::max(graph_.latestVersion(id), produced(id));
    if (version > latest)
        fail(where() + ": handle version " + std::to_string(version) + " was never produced (latest is " +
             std::to_string(latest) + ")");
    if (kind == ResourceKind::Texture) {
        // A history pair swaps its two images every frame, so both take the shape of `current`.
        const ResourceDecl& shape = r.historyOf < desc.resources.size() ? desc.resources[r.historyOf] : r;
        const uint32_t mips = textureMips(desc, shape);
        if (!validMipRange(range, mips))
            checkMipRange(where(), range, mips); // throws, with the reason
    }
    staged_.accesses.push_back({id, version, access, range, clear});
    if (!isWrite(access))
        return version;
    if (version == std::numeric_limits<uint32_t>::max())
        fail(where() + ": too many versions");
    return version + 1;
}

uint32_t PassBuilder::produced(ResourceId id) const {
    uint32_t made = 0;
    for (const AccessDecl& a : staged_.accesses)
        if (a.resource == id && isWrite(a.access))
            made = std::max(made, a.version + 1);
    return made;
}

TextureHandle PassBuilder::sample(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::SampledRead, r, {})};
}
TextureHandle PassBuilder::readStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::StorageRead, r, {})};
}
TextureHandle PassBuilder::writeStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::StorageWrite, r, {})};
}
TextureHandle PassBuilder::readWriteStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::StorageReadWrite, r, {})};
}
TextureHandle PassBuilder::colorAttachment(TextureHandle t, std::optional<ClearValue> clear, uint32_t mip) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::ColorAttachment,
                          SubresourceRange::mip(mip), clear)};
}
TextureHandle PassBuilder::depthAttachment(TextureHandle t, std::optional<ClearValue> clear) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::DepthAttachment,
                          SubresourceRange::mip(0), clear)};
}
TextureHandle PassBuilder::depthReadOnly(TextureHandle t) {
    return {t.id,
            declare(ResourceKind::Texture, t.id, t.version, Access::DepthRead, SubresourceRange::mip(0), {})};
}
TextureHandle PassBuilder::copySource(TextureHandle t) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::TransferSrc, {}, {})};
}
TextureHandle PassBuilder::copyDestination(TextureHandle t) {
    return {t.id, declare(ResourceKind::Texture, t.id, t.version, Access::TransferDst, {}, {})};
}
BufferHandle PassBuilder::read(BufferHandle b, Access access) {
    if (isWrite(access))
        throw GraphError("render graph: pass '" + staged_.name + "' reads a buffer with the write access " +
                         accessName(access));
    return {b.id, declare(ResourceKind::Buffer, b.id, b.version, access, {}, {})};
}
BufferHandle PassBuilder::write(BufferHandle b, Access access) {
    if (!isWrite(access))
        throw GraphError("render graph: pass '" + staged_.name + "' writes a buffer with the read access " +
                         accessName(access));
    return {b.id, declare(ResourceKind::Buffer, b.id, b.version, access, {}, {})};
}
void PassBuilder::sideEffect() {
    staged_.sideEffect = true;
}

RenderGraph::RenderGraph(Extent outputExtent) {
    desc_.outputExtent = outputExtent;
}

void RenderGraph::reset(Extent outputExtent) {
    if (setupDepth_ > 0)
        throw GraphError("render graph: reset() inside a pass's setup");
    // Backwards, so that back() of the spares is this frame's first declaration.
    for (std::size_t i = desc_.resources.size(); i-- > 0;)
        spareResources_.push_back(std::move(desc_.resources[i]));
    for (std::size_t i = desc_.passes.size(); i-- > 0;)
        sparePasses_.push_back(std::move(desc_.passes[i]));
    desc_.resources.clear();
    desc_.passes.clear();
    desc_.outputs.clear();
    desc_.outputExtent = outputExtent;
    latestVersion_.clear();
    versionUndo_.clear();
    execute_.clear();
    callables_.clear();
    importedImages_.clear();
    importedBuffers_.clear();
    externalImages_.clear();
    externalBuffers_.clear();
}

ResourceDecl& RenderGraph::addResource(std::string_view name, ResourceKind kind) {
    if (desc_.resources.size() >= kInvalidId)
        throw GraphError("render graph: too many resources (at '" + std::string(name) + "')");
    if (spareResources_.empty()) {
        desc_.resources.emplace_back();
    } else {
        // Every field back to its default except the name's buffer.
        std::string keep = std::move(spareResources_.back().name);
        spareResources_.pop_back();
        desc_.resources.emplace_back().name = std::move(keep);
    }
    ResourceDecl& d = desc_.resources.back();
    d.name.assign(name);
    d.kind = kind;
    importedImages_.push_back(nullptr);
    importedBuffers_.push_back(nullptr);
    latestVersion_.push_back(0);
    return d;
}

void RenderGraph::setLatestVersion(ResourceId id, uint32_t version) {
    if (setupDepth_ > 0)
        versionUndo_.emplace_back(id, latestVersion_[id]);
    latestVersion_[id] = version;
}

void RenderGraph::rollback(const Mark& mark) {
    for (std::size_t i = versionUndo_.size(); i > mark.undo; --i) {
        const auto [id, old] = versionUndo_[i - 1];
        if (id < mark.resources)
            latestVersion_[id] = old;
    }
    versionUndo_.resize(mark.undo);
    desc_.resources.resize(mark.resources);
    importedImages_.resize(mark.resources);
    importedBuffers_.resize(mark.resources);
    latestVersion_.resize(mark.resources);
    desc_.passes.resize(mark.passes);
    execute_.resize(mark.passes);
    callables_.truncate(mark.callables);
    desc_.outputs.resize(mark.outputs);
}

TextureHandle RenderGraph::createTexture(std::string_view name, const TextureDesc& desc) {
    checkTextureDecl(name, desc, desc_.outputExtent);
    addResource(name, ResourceKind::Texture).texture = desc;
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
    importedImages_[handle.id] = &image;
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
    importedBuffers_[id] = &buffer;
    return {id, 0};
}

HistoryTexture RenderGraph::createHistoryTexture(std::string_view name, const TextureDesc& desc,
                                                 VkImageLayout historyLayout) {
    checkTextureDecl(name, desc, desc_.outputExtent);
    ResourceDecl& current = addResource(name, ResourceKind::Texture);
    current.texture = desc;
    current.hasHistory = true;
    current.historyLayout = historyLayout;
    const ResourceId currentId = lastResource();
    ResourceDecl& previous = addResource(name, ResourceKind::Texture);
    previous.name.append("@previous");
    previous.texture = desc;
    previous.historyOf = currentId;
    return {{currentId, 0}, {lastResource(), 0}};
}

// Transactional: the pass and its accesses are staged and committed only when setup
// returns. A setup that throws leaves the graph as it was (including anything it declared
// itself), so the pass list and the execute callbacks can never get out of step.
PassId RenderGraph::addPassErased(std::string_view name, PassKind kind, SetupRef setup,
                                  StoreExecute storeExecute) {
    const Mark mark{desc_.resources.size(), desc_.passes.size(), desc_.outputs.size(), versionUndo_.size(),
                    callables_.size()};
    PassDecl staged;
    if (!sparePasses_.empty()) {
        staged.name = std::move(sparePasses_.back().name);
        staged.accesses = std::move(sparePasses_.back().accesses);
        staged.accesses.clear();
        sparePasses_.pop_back();
    }
    staged.name.assign(name);
    staged.kind = kind;
    PassBuilder builder(*this, staged);
    ++setupDepth_;
    activeBuilders_.push_back(&builder);
    try {
        setup(builder);
    } catch (...) {
        activeBuilders_.pop_back();
        --setupDepth_;
        rollback(mark);
        throw;
    }
    activeBuilders_.pop_back();
    --setupDepth_;
    if (desc_.passes.size() >= kInvalidId)
        throw GraphError("render graph: too many passes (at '" + staged.name + "')");
    uint32_t entry = PassCallables::kNone;
    try {
        entry = storeExecute();
    } catch (...) {
        rollback(mark);
        throw;
    }
    for (const AccessDecl& a : staged.accesses)
        if (isWrite(a.access) && a.version + 1 > latestVersion_[a.resource])
            setLatestVersion(a.resource, a.version + 1);
    if (setupDepth_ == 0)
        versionUndo_.clear();
    desc_.passes.push_back(std::move(staged));
    execute_.push_back(entry);
    return static_cast<PassId>(desc_.passes.size() - 1);
}

void RenderGraph::checkHandle(const char* what, ResourceKind kind, ResourceId id, uint32_t version) const {
    if (id == kInvalidId || id >= desc_.resources.size())
        throw GraphError(std::string("render graph: ") + what + " names a " + kindName(kind) +
                         " handle this graph did not create");
    const ResourceDecl& r = desc_.resources[id];
    if (r.kind != kind)
        throw GraphError(std::string("render graph: ") + what + " of resource '" + r.name + "': a " +
                         kindName(r.kind) + " used through a " + kindName(kind) + " handle");
    // A setup may mark what its own pass writes: staged versions count (and are rolled back
    // with the output if that setup throws).
    uint32_t latest = latestVersion_[id];
    for (const PassBuilder* builder : activeBuilders_)
        latest = std::max(latest, builder->produced(id));
    if (version > latest)
        throw GraphError(std::string("render graph: ") + what + " of resource '" + r.name +
                         "': handle version " + std::to_string(version) + " was never produced (latest is " +
                         std::to_string(latest) + ")");
}

void RenderGraph::markOutput(TextureHandle texture) {
    checkHandle("markOutput", ResourceKind::Texture, texture.id, texture.version);
    desc_.outputs.push_back({texture.id});
}
void RenderGraph::markOutput(BufferHandle buffer) {
    checkHandle("markOutput", ResourceKind::Buffer, buffer.id, buffer.version);
    desc_.outputs.push_back({buffer.id});
}

} // namespace glint::graph
