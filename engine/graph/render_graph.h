#pragma once
// The declaration API. A frame builds a RenderGraph: resources, then passes whose setup
// step declares accesses (through PassBuilder) and whose execute step records commands
// (through PassContext). Writing a resource returns a new versioned handle; the graph
// derives order, barriers, layouts, usage flags and memory from these declarations.
#include "graph/graph_desc.h"
#include "graph/pass_callables.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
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
    // The newest version this pass's staged writes make of `id` (0: none). A scan of the
    // pass's own accesses, a handful: no map to allocate per pass and frame.
    uint32_t produced(ResourceId id) const;
    const RenderGraph& graph_;
    PassDecl& staged_;
};

// What a pass may be given as its execute step: any callable taking PassContext& (stored
// in the graph's arena, see pass_callables.h), this std::function among them.
using ExecuteFn = std::function<void(PassContext&)>;

// A non-owning reference to a setup callable: addPass runs it before returning, so there
// is nothing to copy or allocate.
class SetupRef {
public:
    template <class F> SetupRef(F& f) : object_(const_cast<void*>(static_cast<const void*>(&f))) {
        call_ = [](void* o, PassBuilder& b) { (*static_cast<F*>(o))(b); };
    }
    void operator()(PassBuilder& b) const { call_(object_, b); }

private:
    void* object_;
    void (*call_)(void*, PassBuilder&);
};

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

    // Empties the graph for the next frame's declarations, keeping every buffer it has:
    // declaring a frame like the last one then allocates nothing (names, access lists and
    // execute callbacks reuse their storage). Call it only once the executor has recorded
    // the frame this graph described.
    void reset(Extent outputExtent);

    TextureHandle createTexture(std::string_view name, const TextureDesc& desc);
    BufferHandle createBuffer(std::string_view name, const BufferDesc& desc);
    TextureHandle importTexture(std::string_view name, gpu::Image& image, const ImportedState& state);
    // Declares an import by shape only (graph tests without a device; such a graph cannot run).
    TextureHandle importTexture(std::string_view name, VkFormat format, Extent extent, uint32_t mips,
                                const ImportedState& state);
    BufferHandle importBuffer(std::string_view name, gpu::Buffer& buffer, const ImportedState& state);
    // A host renderer's own Vulkan objects, without glint's wrapper types (render_graph_import.cpp).
    TextureHandle importTexture(std::string_view name, const ExternalImage& image,
                                const ImportedState& state);
    BufferHandle importBuffer(std::string_view name, const ExternalBuffer& buffer,
                              const ImportedState& state);
    HistoryTexture createHistoryTexture(std::string_view name, const TextureDesc& desc,
                                        VkImageLayout historyLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);

    // `setup(PassBuilder&)` runs before addPass returns; `execute(PassContext&)` is kept
    // (copied or moved into the graph's arena) until reset() or the graph's end.
    template <class Setup, class Execute>
    PassId addPass(std::string_view name, PassKind kind, Setup&& setup, Execute&& execute) {
        using E = std::decay_t<Execute>;
        static_assert(std::is_invocable_v<E&, PassContext&>, "execute must take PassContext&");
        static_assert(std::is_invocable_v<Setup&, PassBuilder&>, "setup must take PassBuilder&");
        auto run = [&setup](PassBuilder& b) { setup(b); }; // also for a plain function
        auto store = [&] { return callables_.add(std::forward<Execute>(execute)); };
        return addPassErased(name, kind, SetupRef(run), StoreExecute(store));
    }

    // The passes producing this resource's last version survive culling.
    void markOutput(TextureHandle texture);
    void markOutput(BufferHandle buffer);

    const GraphDesc& desc() const { return desc_; }
    PassExecute executeFn(PassId pass) const { return {&callables_, execute_[pass]}; }
    gpu::Image* importedImage(ResourceId id) const { return importedImages_[id]; }
    gpu::Buffer* importedBuffer(ResourceId id) const { return importedBuffers_[id]; }

    // The newest version of a resource that any committed write produced.
    uint32_t latestVersion(ResourceId id) const { return latestVersion_[id]; }

private:
    // Everything a setup callback may add, so a throwing setup can be undone.
    struct Mark {
        std::size_t resources, passes, outputs, undo, callables;
    };
    // Stores the execute callable of the pass being committed; returns its entry.
    class StoreExecute {
    public:
        template <class F> StoreExecute(F& f) : object_(&f) {
            call_ = [](void* o) { return (*static_cast<F*>(o))(); };
        }
        uint32_t operator()() const { return call_(object_); }

    private:
        void* object_;
        uint32_t (*call_)(void*);
    };
    PassId addPassErased(std::string_view name, PassKind kind, SetupRef setup, StoreExecute storeExecute);
    // A new resource named `name`, in a declaration reused from an earlier frame if there is one.
    ResourceDecl& addResource(std::string_view name, ResourceKind kind);
    ResourceId lastResource() const { return static_cast<ResourceId>(desc_.resources.size() - 1); }
    void checkHandle(const char* what, ResourceKind kind, ResourceId id, uint32_t version) const;
    void setLatestVersion(ResourceId id, uint32_t version);
    void rollback(const Mark& mark);
    GraphDesc desc_;
    std::vector<uint32_t> latestVersion_;
    uint32_t setupDepth_ = 0; // > 0 while a setup callback runs (it may declare more)
    // Builders whose setup is running: their staged writes count for markOutput.
    std::vector<const PassBuilder*> activeBuilders_;
    std::vector<std::pair<ResourceId, uint32_t>> versionUndo_; // (id, old latest) while in setup
    std::vector<uint32_t> execute_;                            // per pass: its entry in callables_
    PassCallables callables_;
    // Declarations of earlier frames, emptied, whose names and access lists keep their
    // capacity (back() is the first to be reused, so each index gets its own again).
    std::vector<ResourceDecl> spareResources_;
    std::vector<PassDecl> sparePasses_;
    std::vector<gpu::Image*> importedImages_;
    std::vector<gpu::Buffer*> importedBuffers_;
    // Non-owning wrappers of ExternalImage/ExternalBuffer imports; shared so that a graph
    // stays copyable and the wrappers outlive the executor's use of this graph.
    std::vector<std::shared_ptr<gpu::Image>> externalImages_;
    std::vector<std::shared_ptr<gpu::Buffer>> externalBuffers_;
};

} // namespace glint::graph
