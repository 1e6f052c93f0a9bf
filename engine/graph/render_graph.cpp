#include "graph/render_graph.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/access_info.h"

namespace glint::graph {

uint32_t PassBuilder::declare(ResourceId id, uint32_t version, Access access, SubresourceRange range,
                              std::optional<ClearValue> clear) {
    if (id == kInvalidId || id >= desc_.resources.size())
        throw Error("render graph: pass '" + desc_.passes[pass_].name + "' uses an invalid handle (" +
                    accessName(access) + ")");
    desc_.passes[pass_].accesses.push_back({id, version, access, range, clear});
    return isWrite(access) ? version + 1 : version;
}

TextureHandle PassBuilder::sample(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(t.id, t.version, Access::SampledRead, r, {})};
}
TextureHandle PassBuilder::readStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(t.id, t.version, Access::StorageRead, r, {})};
}
TextureHandle PassBuilder::writeStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(t.id, t.version, Access::StorageWrite, r, {})};
}
TextureHandle PassBuilder::readWriteStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declare(t.id, t.version, Access::StorageReadWrite, r, {})};
}
TextureHandle PassBuilder::colorAttachment(TextureHandle t, std::optional<ClearValue> clear, uint32_t mip) {
    return {t.id, declare(t.id, t.version, Access::ColorAttachment, SubresourceRange::mip(mip), clear)};
}
TextureHandle PassBuilder::depthAttachment(TextureHandle t, std::optional<ClearValue> clear) {
    return {t.id, declare(t.id, t.version, Access::DepthAttachment, SubresourceRange::mip(0), clear)};
}
TextureHandle PassBuilder::depthReadOnly(TextureHandle t) {
    return {t.id, declare(t.id, t.version, Access::DepthRead, SubresourceRange::mip(0), {})};
}
TextureHandle PassBuilder::copySource(TextureHandle t) {
    return {t.id, declare(t.id, t.version, Access::TransferSrc, {}, {})};
}
TextureHandle PassBuilder::copyDestination(TextureHandle t) {
    return {t.id, declare(t.id, t.version, Access::TransferDst, {}, {})};
}
BufferHandle PassBuilder::read(BufferHandle b, Access access) {
    return {b.id, declare(b.id, b.version, access, {}, {})};
}
BufferHandle PassBuilder::write(BufferHandle b, Access access) {
    return {b.id, declare(b.id, b.version, access, {}, {})};
}
void PassBuilder::sideEffect() {
    desc_.passes[pass_].sideEffect = true;
}

RenderGraph::RenderGraph(Extent outputExtent) {
    desc_.outputExtent = outputExtent;
}

ResourceId RenderGraph::addResource(ResourceDecl decl) {
    desc_.resources.push_back(std::move(decl));
    importedImages_.push_back(nullptr);
    importedBuffers_.push_back(nullptr);
    return static_cast<ResourceId>(desc_.resources.size() - 1);
}

TextureHandle RenderGraph::createTexture(std::string name, const TextureDesc& desc) {
    ResourceDecl d;
    d.name = std::move(name);
    d.kind = ResourceKind::Texture;
    d.texture = desc;
    return {addResource(std::move(d)), 0};
}

BufferHandle RenderGraph::createBuffer(std::string name, const BufferDesc& desc) {
    ResourceDecl d;
    d.name = std::move(name);
    d.kind = ResourceKind::Buffer;
    d.buffer = desc;
    return {addResource(std::move(d)), 0};
}

TextureHandle RenderGraph::importTexture(std::string name, VkFormat format, Extent extent, uint32_t mips,
                                         const ImportedState& state) {
    ResourceDecl d;
    d.name = std::move(name);
    d.kind = ResourceKind::Texture;
    d.texture.format = format;
    d.texture.size = TextureSize::absolute(extent.width, extent.height);
    d.texture.mipLevels = mips;
    d.imported = true;
    d.importedState = state;
    d.importedExtent = extent;
    d.importedMips = mips;
    return {addResource(std::move(d)), 0};
}

TextureHandle RenderGraph::importTexture(std::string name, gpu::Image& image, const ImportedState& state) {
    const gpu::ImageDesc& i = image.desc();
    const TextureHandle handle =
        importTexture(std::move(name), i.format, {i.width, i.height}, i.mipLevels, state);
    desc_.resources[handle.id].texture.layers = i.arrayLayers;
    desc_.resources[handle.id].importedImageUsage = i.usage;
    importedImages_[handle.id] = &image;
    return handle;
}

BufferHandle RenderGraph::importBuffer(std::string name, gpu::Buffer& buffer, const ImportedState& state) {
    ResourceDecl d;
    d.name = std::move(name);
    d.kind = ResourceKind::Buffer;
    d.buffer.size = buffer.size();
    d.imported = true;
    d.importedState = state;
    const ResourceId id = addResource(std::move(d));
    importedBuffers_[id] = &buffer;
    return {id, 0};
}

HistoryTexture RenderGraph::createHistoryTexture(std::string name, const TextureDesc& desc,
                                                 VkImageLayout historyLayout) {
    ResourceDecl current;
    current.name = name;
    current.texture = desc;
    current.hasHistory = true;
    current.historyLayout = historyLayout;
    const ResourceId currentId = addResource(std::move(current));
    ResourceDecl previous;
    previous.name = name + "@previous";
    previous.texture = desc;
    previous.historyOf = currentId;
    const ResourceId previousId = addResource(std::move(previous));
    return {{currentId, 0}, {previousId, 0}};
}

PassId RenderGraph::addPass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                            ExecuteFn execute) {
    PassDecl pass;
    pass.name = std::move(name);
    pass.kind = kind;
    desc_.passes.push_back(std::move(pass));
    const auto id = static_cast<PassId>(desc_.passes.size() - 1);
    PassBuilder builder(desc_, id);
    setup(builder);
    execute_.push_back(std::move(execute));
    return id;
}

void RenderGraph::markOutput(TextureHandle texture) {
    desc_.outputs.push_back({texture.id});
}
void RenderGraph::markOutput(BufferHandle buffer) {
    desc_.outputs.push_back({buffer.id});
}

} // namespace glint::graph
