#pragma once
// The declaration API. A frame builds a RenderGraph: resources, then passes whose setup
// step declares accesses (through PassBuilder) and whose execute step records commands
// (through PassContext). Writing a resource returns a new versioned handle; the graph
// derives order, barriers, layouts, usage flags and memory from these declarations.
#include "graph/graph_desc.h"

#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace glint::gpu {
class Buffer;
class Image;
} // namespace glint::gpu

namespace glint::graph {

class PassContext;
class RenderGraph;

struct TextureHandle {
    ResourceId id = kInvalidId;
    uint32_t version = 0;
    bool valid() const { return id != kInvalidId; }
};

struct BufferHandle {
    ResourceId id = kInvalidId;
    uint32_t version = 0;
    bool valid() const { return id != kInvalidId; }
};

// `previous` reads what `current` held at the end of the last frame (zero on the first).
struct HistoryTexture {
    TextureHandle current;
    TextureHandle previous;
};

class PassBuilder {
public:
    TextureHandle sample(TextureHandle texture, SubresourceRange range = {});
    TextureHandle readStorage(TextureHandle texture, SubresourceRange range = {});
    [[nodiscard]] TextureHandle writeStorage(TextureHandle texture, SubresourceRange range = {});
    [[nodiscard]] TextureHandle readWriteStorage(TextureHandle texture, SubresourceRange range = {});
    [[nodiscard]] TextureHandle colorAttachment(TextureHandle texture, std::optional<ClearValue> clear = {},
                                                uint32_t mip = 0);
    [[nodiscard]] TextureHandle depthAttachment(TextureHandle texture, std::optional<ClearValue> clear = {});
    TextureHandle depthReadOnly(TextureHandle texture);
    TextureHandle copySource(TextureHandle texture);
    [[nodiscard]] TextureHandle copyDestination(TextureHandle texture);

    BufferHandle read(BufferHandle buffer, Access access);
    [[nodiscard]] BufferHandle write(BufferHandle buffer, Access access);

    // The pass does something outside the graph (e.g. a readback): never cull it.
    void sideEffect();

private:
    friend class RenderGraph;
    // Accesses go to `staged`, which the graph commits only once setup has returned.
    PassBuilder(const RenderGraph& graph, PassDecl& staged) : graph_(graph), staged_(staged) {}
    uint32_t declare(ResourceKind kind, ResourceId id, uint32_t version, Access access,
                     SubresourceRange range, std::optional<ClearValue> clear);
    const RenderGraph& graph_;
    PassDecl& staged_;
    std::unordered_map<ResourceId, uint32_t> produced_; // versions this pass's writes make
};

using ExecuteFn = std::function<void(PassContext&)>;

// A VkImage (and views) a host renderer owns. The host keeps them alive until every frame
// that used them has completed; glint creates and destroys nothing for them.
struct ExternalImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE; // all mips and layers
    VkFormat format = VK_FORMAT_UNDEFINED;
    Extent extent;
    uint32_t mipLevels = 1;
    uint32_t arrayLayers = 1;
    VkImageUsageFlags usage = 0; // the usage it was created with (checked against the accesses)
    // One single-mip view per mip, needed only when a pass addresses single mips of a
    // multi-mip image (e.g. a Hi-Z pyramid the host owns).
    std::vector<VkImageView> mipViews;
};

// A VkBuffer a host renderer owns, used from offset 0 for `size` bytes.
struct ExternalBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0; // the usage it was created with (checked against the accesses)
};

class RenderGraph {
public:
    explicit RenderGraph(Extent outputExtent);

    TextureHandle createTexture(std::string name, const TextureDesc& desc);
    BufferHandle createBuffer(std::string name, const BufferDesc& desc);
    TextureHandle importTexture(std::string name, gpu::Image& image, const ImportedState& state);
    // Declares an import by shape only (graph tests without a device; such a graph cannot run).
    TextureHandle importTexture(std::string name, VkFormat format, Extent extent, uint32_t mips,
                                const ImportedState& state);
    BufferHandle importBuffer(std::string name, gpu::Buffer& buffer, const ImportedState& state);
    // A host renderer's own Vulkan objects, without glint's wrapper types (render_graph_import.cpp).
    TextureHandle importTexture(std::string name, const ExternalImage& image, const ImportedState& state);
    BufferHandle importBuffer(std::string name, const ExternalBuffer& buffer, const ImportedState& state);
    HistoryTexture createHistoryTexture(std::string name, const TextureDesc& desc,
                                        VkImageLayout historyLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);

    PassId addPass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                   ExecuteFn execute);

    // The passes producing this resource's last version survive culling.
    void markOutput(TextureHandle texture);
    void markOutput(BufferHandle buffer);

    const GraphDesc& desc() const { return desc_; }
    const ExecuteFn& executeFn(PassId pass) const { return execute_[pass]; }
    gpu::Image* importedImage(ResourceId id) const { return importedImages_[id]; }
    gpu::Buffer* importedBuffer(ResourceId id) const { return importedBuffers_[id]; }

    // The newest version of a resource that any committed write produced.
    uint32_t latestVersion(ResourceId id) const { return latestVersion_[id]; }

private:
    // Everything a setup callback may add, so a throwing setup can be undone.
    struct Mark {
        std::size_t resources, passes, outputs, undo;
    };
    ResourceId addResource(ResourceDecl decl);
    void checkHandle(const char* what, ResourceKind kind, ResourceId id, uint32_t version) const;
    void setLatestVersion(ResourceId id, uint32_t version);
    void rollback(const Mark& mark);
    GraphDesc desc_;
    std::vector<uint32_t> latestVersion_;
    uint32_t setupDepth_ = 0; // > 0 while a setup callback runs (it may declare more)
    // Builders whose setup is running: their staged writes count for markOutput.
    std::vector<const PassBuilder*> activeBuilders_;
    std::vector<std::pair<ResourceId, uint32_t>> versionUndo_; // (id, old latest) while in setup
    std::vector<ExecuteFn> execute_;
    std::vector<gpu::Image*> importedImages_;
    std::vector<gpu::Buffer*> importedBuffers_;
    // Non-owning wrappers of ExternalImage/ExternalBuffer imports; shared so that a graph
    // stays copyable and the wrappers outlive the executor's use of this graph.
    std::vector<std::shared_ptr<gpu::Image>> externalImages_;
    std::vector<std::shared_ptr<gpu::Buffer>> externalBuffers_;
};

} // namespace glint::graph
