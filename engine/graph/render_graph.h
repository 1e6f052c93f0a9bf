#pragma once
// The declaration API. A frame builds a RenderGraph: resources, then passes whose setup
// step declares accesses (through PassBuilder) and whose execute step records commands
// (through PassContext). Writing a resource returns a new versioned handle; the graph
// derives order, barriers, layouts, usage flags and memory from these declarations.
#include "graph/declared_names.h"
#include "graph/graph_desc.h"
#include "graph/pass_callables.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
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
    // Everything a setup callback may add, so a throwing setup can be undone.
    struct Mark {
        std::size_t resources, passes, outputs, undo, callables;
    };
    // The accesses of a pass that no other pass's setup interrupts go straight into the
    // declaration it will be committed as (the next free one); a nested pass's setup
    // moves them to a staging list first (RenderGraph::beginSetup). The graph commits the
    // pass only once setup has returned.
    PassBuilder(RenderGraph& graph, std::string_view name, PassKind kind)
        : graph_(graph), name_(name), kind_(kind) {}
    // The fast test of every texture access; the rest goes to declareChecked.
    uint32_t declareTexture(ResourceId id, uint32_t version, Access access, SubresourceRange range,
                            const std::optional<ClearValue>& clear = std::nullopt);
    uint32_t declareBuffer(ResourceId id, uint32_t version, Access access);
    // Appends one access in place (no 44-byte temporary to copy): the fast paths' store.
    void append(ResourceId id, uint32_t version, Access access, SubresourceRange range);
    // After appending a write of `version`: an in-place builder raises the version now.
    void staged(ResourceId id, uint32_t version);
    // declare() with every check and its message (the fast path's fallback).
    uint32_t declareChecked(ResourceKind kind, ResourceId id, uint32_t version, Access access,
                            SubresourceRange range, const std::optional<ClearValue>& clear);
    // The newest version this pass's staged writes make of `id` (0: none). A scan of the
    // pass's own accesses, a handful: no map to allocate per pass and frame.
    uint32_t produced(ResourceId id) const;
    std::string passLabel() const;
    RenderGraph& graph_;
    std::string_view name_; // the caller's, alive until addPass returns
    PassKind kind_;
    bool sideEffect_ = false;
    bool inPlace_ = false; // accesses_ is the next free pass declaration's list
    // Both set by RenderGraph::beginSetup (no defaults to store first, once per pass).
    std::vector<AccessDecl>* accesses_;
    Mark mark_;
};

// What a pass may be given as its execute step: any callable taking PassContext& (stored
// in the graph's arena, see pass_callables.h), this std::function among them.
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
    // Transactional: the pass and its accesses are staged and committed only when setup
    // returns. A setup that throws leaves the graph as it was (including anything it
    // declared itself), so the pass list and the execute callbacks can never get out of
    // step. Inline, so that the setup is called directly (no type-erased trampoline).
    template <class Setup, class Execute>
    PassId addPass(std::string_view name, PassKind kind, Setup&& setup, Execute&& execute) {
        static_assert(std::is_invocable_v<std::decay_t<Execute>&, PassContext&>,
                      "execute must take PassContext&");
        static_assert(std::is_invocable_v<Setup&, PassBuilder&>, "setup must take PassBuilder&");
        PassBuilder builder(*this, name, kind);
        beginSetup(builder);
        try {
            setup(builder);
        } catch (...) {
            endSetup(builder, true);
            throw;
        }
        finishSetup(builder);
        uint32_t entry = PassCallables::kNone;
        try {
            entry = callables_.add(std::forward<Execute>(execute));
        } catch (...) {
            rollback(builder.mark_);
            throw;
        }
        return commitPass(builder, entry);
    }

    // The passes producing this resource's last version survive culling.
    void markOutput(TextureHandle texture);
    void markOutput(BufferHandle buffer);

    // What has been declared since the last reset(). Take it again after declaring more:
    // until desc() is called, the graph may also hold last frame's unused declarations
    // (it moves them aside then, so two threads must not call it at once on one graph).
    const GraphDesc& desc() const {
        if (desc_.resources.size() != resourceCount_ || desc_.passes.size() != passCount_)
            setSparesAside();
        return desc_;
    }
    PassExecute executeFn(PassId pass) const { return {&callables_, execute_[pass]}; }
    gpu::Image* importedImage(ResourceId id) const {
        return id < imports_.size() ? imports_[id].image : nullptr;
    }
    gpu::Buffer* importedBuffer(ResourceId id) const {
        return id < imports_.size() ? imports_[id].buffer : nullptr;
    }

    // The newest version of a resource that any committed write produced.
    uint32_t latestVersion(ResourceId id) const {
        return stagedWrites_.empty() ? states_[id].latest : committedLatest(id);
    }

private:
    friend class PassBuilder;
    using Mark = PassBuilder::Mark;
    // What PassBuilder checks of a resource on every access, 8 bytes instead of the
    // 176-byte ResourceDecl.
    struct ResourceState {
        // `usable`: what the fast access paths accept without looking further, one bit test.
        // kTextureWithMip: a texture with at least one mip, so that mip 0 and "all mips" are
        // valid ranges (not so only for a relative texture declared with 0 mips while the
        // output extent is empty, the one case the declaration checks leave to the compiler).
        static constexpr uint8_t kTextureWithMip = 1, kBuffer = 2;
        // latestVersion(), or during an outermost in-place setup the version that setup's
        // own writes made (stagedWrites_ holds what it was).
        uint32_t latest = 0;
        uint8_t usable = 0;
    };
    static ResourceState textureState(uint32_t mipLevels) {
        return {0, mipLevels != 0 ? ResourceState::kTextureWithMip : uint8_t(0)};
    }
    struct ImportedObjects {
        gpu::Image* image = nullptr;
        gpu::Buffer* buffer = nullptr;
    };
    ImportedObjects& importedObjects(ResourceId id); // grows imports_ up to `id`
    // A write of the outermost in-place setup making version `made` of `id` (stagedWrites_).
    void stageWrite(ResourceId id, uint32_t made);
    void unstageWrites();
    uint32_t committedLatest(ResourceId id) const;
    void beginSetup(PassBuilder& builder);
    void beginSetupSlow(PassBuilder& builder); // a new declaration, or a nested setup
    void endSetup(PassBuilder& builder, bool failed);
    void finishSetup(PassBuilder& builder); // endSetup(builder, false), inline
    [[noreturn]] static void tooManyPasses(std::string_view name);
    // Inline for an outermost pass declared in place; the others take commitPassSlow.
    PassId commitPass(const PassBuilder& builder, uint32_t executeEntry);
    PassId commitPassSlow(const PassBuilder& builder, uint32_t executeEntry);
    // A new resource named `name` with every other field at its default, in a declaration
    // reused from an earlier frame if there is one.
    ResourceDecl& addResource(std::string_view name, ResourceKind kind);
    // createTexture for everything but a description equal to the one this place had last
    // frame, checked against the same output extent.
    TextureHandle createTextureSlow(std::string_view name, const TextureDesc& desc);
    ResourceDecl& appendResource(); // past the reused ones: a spare or a new one
    [[noreturn]] static void tooManyResources(std::string_view name);
    ResourceId lastResource() const { return static_cast<ResourceId>(resourceCount_ - 1); }
    // Whether checkTextureDecl would surely pass `desc` (a few compares, no extent math):
    // only the others pay for the full check, which throws or passes as it always did.
    bool plainlyValid(const TextureDesc& desc) const;
    bool checkedBefore(const TextureDesc& desc) const;
    void checkTexture(std::string_view name, const TextureDesc& desc);
    void checkHandle(const char* what, ResourceKind kind, ResourceId id, uint32_t version) const;
    void rollback(const Mark& mark);
    // Moves the declarations past the counts (last frame's, not reused) into the spares,
    // so desc() holds exactly this frame's.
    void setSparesAside() const;
    // The next free pass declaration (reused, a spare, or new), past passCount_.
    PassDecl& nextPass() const;
    PassDecl& appendPass() const; // past the reused ones: a spare or a new one
    // A builder writing into the next free pass declaration moves its accesses to its
    // staging list (something else needs that declaration).
    void stageInPlaceBuilder() const;
    std::vector<AccessDecl>& stagingList(std::size_t depth) const;

    // desc_.resources and desc_.passes hold this frame's declarations up to the counts;
    // past them, until desc() sets them aside, last frame's, reused in place by the next
    // declarations (the same index usually gets the same name, which is then not even
    // rewritten). Mutable for desc(): what it moves is invisible to the caller.
    mutable GraphDesc desc_;
    std::size_t resourceCount_ = 0;
    std::size_t passCount_ = 0;
    std::vector<ResourceState> states_; // per resource
    uint32_t setupDepth_ = 0;           // > 0 while a setup callback runs (it may declare more)
    // Builders whose setup is running: their staged writes count for markOutput.
    mutable std::vector<PassBuilder*> activeBuilders_;
    // Per setup nesting depth: the accesses of a pass whose setup was interrupted by a
    // nested pass's (they keep capacity).
    // A list, so that a deeper setup's new entry leaves the outer ones where they are.
    mutable std::list<std::vector<AccessDecl>> staging_;
    std::vector<std::pair<ResourceId, uint32_t>> versionUndo_; // (id, old latest) while in setup
    // (id, committed latest) of each version the running outermost in-place setup raised as
    // it declared its writes, so that its commit needs no pass over its accesses. Undone by
    // a rollback, and before a nested setup starts (which must not see them); latestVersion()
    // answers the committed value meanwhile.
    std::vector<std::pair<ResourceId, uint32_t>> stagedWrites_;
    std::vector<uint32_t> execute_; // per pass: its entry in callables_
    PassCallables callables_;
    // Declarations of earlier frames that desc() set aside, whose names and access lists
    // keep their capacity for a later, larger frame.
    mutable std::vector<ResourceDecl> spareResources_;
    mutable std::vector<PassDecl> sparePasses_;
    // Formats below 256 (all that gpu::formatInfo knows) that passed the format check once:
    // a bit test instead of formatInfo's lookup per texture.
    uint64_t knownFormats_[4]{};
    // Per declaration in desc_.resources (reused or not): its `texture` passed
    // checkTextureDecl against the current output extent (createTexture's).
    mutable std::vector<uint8_t> checkedTexture_;
    // Per resource up to the last import (only imports have objects): other declarations
    // do not touch it.
    std::vector<ImportedObjects> imports_;
    // Non-owning wrappers of ExternalImage/ExternalBuffer imports; shared so that a graph
    // stays copyable and the wrappers outlive the executor's use of this graph.
    std::vector<std::shared_ptr<gpu::Image>> externalImages_;
    std::vector<std::shared_ptr<gpu::Buffer>> externalBuffers_;
};

} // namespace glint::graph

// The fast paths of declaring, inline in the frame code that declares.
#include "graph/render_graph_inline.h"
