#pragma once
// RenderGraph's and PassBuilder's fast paths, inline in the frame code that declares: the
// usual texture access, texture creation and pass commit of a frame that declares what
// the last one did (RenderGraph reuses last frame's declarations in place). Anything else
// goes to the out-of-line paths in render_graph.cpp and render_graph_resources.cpp, which
// make every check in order, with its message. Included by render_graph.h only.
#include "graph/render_graph.h"

namespace glint::graph {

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
    // versionUndo_ is empty: only a nested pass's commit adds to it, and a nested pass ends
    // declaring in place (commitPassSlow clears it then).
    stagedWrites_.clear();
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
