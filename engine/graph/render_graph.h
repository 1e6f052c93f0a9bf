#pragma once
// The declaration API. A frame builds a RenderGraph: resources, then passes whose setup
// step declares accesses (through PassBuilder) and whose execute step records commands
// (through PassContext). Writing a resource returns a new versioned handle; the graph
// derives order, barriers, layouts, usage flags and memory from these declarations.
#include "graph/detail/declared_names.h"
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

[[gnu::always_inline]] inline void RenderGraph::stageWrite(ResourceId id, uint32_t made) {
    uint32_t& latest = states_[id].latest;
    if (made > latest) {
        stagedWrites_.emplace_back(id, latest);
        latest = made;
    }
}

[[gnu::always_inline]] inline void PassBuilder::staged(ResourceId id, uint32_t version) {
    if (inPlace_)
        graph_.stageWrite(id, version + 1);
}

// `desc` equal to the one last frame's declaration in the same place had (the usual case:
// frame code declares the same textures in the same order), which passed the checks against
// the same output extent, passes them again: a 32-byte compare instead of the checks.
inline bool RenderGraph::checkedBefore(const TextureDesc& desc) const {
    static_assert(sizeof(TextureDesc) == 32, "compared as four words: no padding");
    const std::size_t i = resourceCount_;
    if (!(desc_.resources.begin() + i < desc_.resources.end()) || !checkedTexture_[i])
        return false;
    const auto* a = reinterpret_cast<const char*>(&desc_.resources[i].texture);
    const auto* b = reinterpret_cast<const char*>(&desc);
    using detail::loadBytes;
    return ((loadBytes<uint64_t>(a) ^ loadBytes<uint64_t>(b)) |
            (loadBytes<uint64_t>(a + 8) ^ loadBytes<uint64_t>(b + 8)) |
            (loadBytes<uint64_t>(a + 16) ^ loadBytes<uint64_t>(b + 16)) |
            (loadBytes<uint64_t>(a + 24) ^ loadBytes<uint64_t>(b + 24))) == 0;
}

// Frame code declares the same textures in the same order every frame, so the place a
// texture lands in usually holds last frame's declaration of it. checkedTexture_ set there
// means createTexture made that declaration (every field but the name and the description
// at its default, see addResource) and its description passed the checks against this
// output extent: with an equal description only the name is left to assign. Inline, that
// skips the call, the checks, resetting the other 14 fields, and the declaration's last
// cache lines.
inline TextureHandle RenderGraph::createTexture(std::string_view name, const TextureDesc& desc) {
    const std::size_t i = resourceCount_;
    if (i < kInvalidId && checkedBefore(desc)) [[likely]] {
        detail::assignName(desc_.resources[i].name, name);
        states_.push_back(textureState(desc.mipLevels));
        ++resourceCount_;
        return {static_cast<ResourceId>(i), 0};
    }
    return createTextureSlow(name, desc);
}

// An outermost pass whose accesses went straight into its declaration (no nested pass, no
// desc() during its setup): every frame's usual pass, inline in addPass. Its accesses are
// not walked again.
inline PassId RenderGraph::commitPass(const PassBuilder& builder, uint32_t executeEntry) {
    if (setupDepth_ != 0 || !builder.inPlace_) [[unlikely]]
        return commitPassSlow(builder, executeEntry);
    // Its writes raised their versions as they were declared (stageWrite): they are final.
    stagedWrites_.clear();
    versionUndo_.clear(); // nested passes committed during this setup are final now
    static_assert(sizeof(PassDecl) == 72, "a new PassDecl field must be set here too");
    PassDecl& p = desc_.passes[passCount_]; // builder.accesses_ is its list
    detail::assignName(p.name, builder.name_);
    p.kind = builder.kind_;
    p.sideEffect = builder.sideEffect_;
    execute_.push_back(executeEntry);
    return static_cast<PassId>(passCount_++);
}

// Mip ranges that fit every texture with at least one mip (ResourceState::kTextureWithMip).
inline bool fitsAnyTexture(SubresourceRange range) {
    return range.baseMip == 0 && (range.mipCount == 1 || range.mipCount == kAllMips);
}

// Every handle is checked against this graph when it is declared. The usual texture access
// (a handle of this graph, a texture, a version already committed, a mip range every
// texture has) passes a few compares on 8 bytes of state, inline in the caller's setup;
// anything else takes declareChecked, which makes every check in order, with its message.
// Every texture access kind is valid for a texture (validFor).
[[gnu::always_inline]] inline void PassBuilder::append(ResourceId id, uint32_t version, Access access,
                                                       SubresourceRange range) {
    // emplace_back() stores zeros and the defaults straight into the list; the fields
    // overwrite them there. push_back({...}) built the whole declaration on the stack and
    // copied it (about 20 instructions more per access).
    AccessDecl& a = accesses_->emplace_back();
    a.resource = id;
    a.version = version;
    a.access = access;
    a.range = range;
}

[[gnu::always_inline]] inline uint32_t PassBuilder::declareTexture(ResourceId id, uint32_t version,
                                                                   Access access, SubresourceRange range,
                                                                   const std::optional<ClearValue>& clear) {
    if (id < graph_.resourceCount_) [[likely]] {
        const RenderGraph::ResourceState s = graph_.states_[id];
        // A version already made (committed, or by this pass's own staged writes). A write
        // needs version < latest + 1, which wraps only at UINT32_MAX (declareChecked handles
        // that); for a read version <= latest is the same.
        const bool made = isWrite(access) ? version < s.latest + 1 : version <= s.latest;
        if ((s.usable & RenderGraph::ResourceState::kTextureWithMip) && made && fitsAnyTexture(range))
            [[likely]] {
            append(id, version, access, range);
            if (clear)
                accesses_->back().clear = *clear;
            if (!isWrite(access))
                return version;
            staged(id, version);
            return version + 1;
        }
    }
    return declareChecked(ResourceKind::Texture, id, version, access, range, clear);
}

inline TextureHandle PassBuilder::sample(TextureHandle t, SubresourceRange r) {
    return {t.id, declareTexture(t.id, t.version, Access::SampledRead, r)};
}
inline TextureHandle PassBuilder::readStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declareTexture(t.id, t.version, Access::StorageRead, r)};
}
inline TextureHandle PassBuilder::writeStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declareTexture(t.id, t.version, Access::StorageWrite, r)};
}
inline TextureHandle PassBuilder::readWriteStorage(TextureHandle t, SubresourceRange r) {
    return {t.id, declareTexture(t.id, t.version, Access::StorageReadWrite, r)};
}
inline TextureHandle PassBuilder::colorAttachment(TextureHandle t, std::optional<ClearValue> clear,
                                                  uint32_t mip) {
    return {t.id,
            declareTexture(t.id, t.version, Access::ColorAttachment, SubresourceRange::mip(mip), clear)};
}
inline TextureHandle PassBuilder::depthAttachment(TextureHandle t, std::optional<ClearValue> clear) {
    return {t.id, declareTexture(t.id, t.version, Access::DepthAttachment, SubresourceRange::mip(0), clear)};
}
inline TextureHandle PassBuilder::depthReadOnly(TextureHandle t) {
    return {t.id, declareTexture(t.id, t.version, Access::DepthRead, SubresourceRange::mip(0))};
}
inline TextureHandle PassBuilder::copySource(TextureHandle t) {
    return {t.id, declareTexture(t.id, t.version, Access::TransferSrc, {})};
}
inline TextureHandle PassBuilder::copyDestination(TextureHandle t) {
    return {t.id, declareTexture(t.id, t.version, Access::TransferDst, {})};
}
// The usual case inline: an outermost pass reusing last frame's declaration in place.
inline void RenderGraph::beginSetup(PassBuilder& builder) {
    if (setupDepth_ == 0 && desc_.passes.begin() + passCount_ < desc_.passes.end()) [[likely]] {
        // No undo entries outside a setup: an outermost commit clears them, a rollback
        // truncates them to what they were when its setup began.
        builder.mark_ = {resourceCount_, passCount_, desc_.outputs.size(), 0, callables_.size()};
        builder.accesses_ = &desc_.passes[passCount_].accesses;
        builder.inPlace_ = true;
        builder.accesses_->clear();
        ++setupDepth_;
        activeBuilders_.push_back(&builder);
        return;
    }
    beginSetupSlow(builder);
}

inline void RenderGraph::finishSetup(PassBuilder& builder) {
    activeBuilders_.pop_back();
    --setupDepth_;
    if (passCount_ >= kInvalidId) [[unlikely]]
        tooManyPasses(builder.name_);
}

inline void PassBuilder::sideEffect() {
    sideEffect_ = true;
}

} // namespace glint::graph
