#include "graph/render_graph.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/compiler.h"
#include "graph/declared_names.h"
#include "graph/detail/access_info.h"
#include "graph/detail/declaration_checks.h"

#include <algorithm>
#include <limits>

namespace glint::graph {
namespace {

const char* kindName(ResourceKind kind) {
    return kind == ResourceKind::Texture ? "texture" : "buffer";
}

// Per resource kind, bit a set when validFor(a, kind): a shift and a test on the hot path.
struct ValidAccessMasks {
    uint32_t bits[kResourceKindCount] = {};
    ValidAccessMasks() {
        for (std::size_t k = 0; k < kResourceKindCount; ++k)
            for (std::size_t a = 0; a < kAccessCount; ++a)
                if (validFor(static_cast<Access>(a), static_cast<ResourceKind>(k)))
                    bits[k] |= 1u << a;
    }
};
static_assert(kAccessCount <= 32);

bool validAccess(Access access, ResourceKind kind) {
    static const ValidAccessMasks masks; // buffer accesses only: texture ones are all valid
    const auto a = static_cast<uint32_t>(access);
    return a < kAccessCount && (masks.bits[static_cast<std::size_t>(kind)] >> a & 1u) != 0;
}

} // namespace

std::string PassBuilder::passLabel() const {
    return "pass '" + std::string(name_) + "'";
}

// Buffer accesses: as PassBuilder::declareTexture, with the access kind checked too.
inline uint32_t PassBuilder::declareBuffer(ResourceId id, uint32_t version, Access access) {
    const RenderGraph& g = graph_;
    if (id < g.resourceCount_) [[likely]] {
        const RenderGraph::ResourceState s = g.states_[id];
        if ((s.usable & RenderGraph::ResourceState::kBuffer) && version < s.latest + 1 &&
            validAccess(access, ResourceKind::Buffer)) [[likely]] {
            append(id, version, access, {});
            if (!isWrite(access))
                return version;
            staged(id, version);
            return version + 1;
        }
    }
    return declareChecked(ResourceKind::Buffer, id, version, access, {}, {});
}

uint32_t PassBuilder::declareChecked(ResourceKind kind, ResourceId id, uint32_t version, Access access,
                                     SubresourceRange range, const std::optional<ClearValue>& clear) {
    const GraphDesc& desc = graph_.desc_;
    // Messages are built only on failure: this runs for every access of every frame.
    auto pass = [&] { return passLabel() + " " + accessName(access); };
    auto fail = [&](const std::string& message) { throw GraphError("render graph: " + message); };
    if (id == kInvalidId || id >= graph_.resourceCount_)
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
        const ResourceDecl& shape = r.historyOf < graph_.resourceCount_ ? desc.resources[r.historyOf] : r;
        const uint32_t mips = textureMips(desc, shape);
        if (!validMipRange(range, mips))
            checkMipRange(where(), range, mips); // throws, with the reason
    }
    accesses_->push_back({id, version, access, range, clear});
    if (!isWrite(access))
        return version;
    if (version == std::numeric_limits<uint32_t>::max())
        fail(where() + ": too many versions");
    staged(id, version);
    return version + 1;
}

uint32_t PassBuilder::produced(ResourceId id) const {
    uint32_t made = 0;
    for (const AccessDecl& a : *accesses_)
        if (a.resource == id && isWrite(a.access))
            made = std::max(made, a.version + 1);
    return made;
}

BufferHandle PassBuilder::read(BufferHandle b, Access access) {
    if (isWrite(access))
        throw GraphError("render graph: " + passLabel() + " reads a buffer with the write access " +
                         accessName(access));
    return {b.id, declareBuffer(b.id, b.version, access)};
}
BufferHandle PassBuilder::write(BufferHandle b, Access access) {
    if (!isWrite(access))
        throw GraphError("render graph: " + passLabel() + " writes a buffer with the read access " +
                         accessName(access));
    return {b.id, declareBuffer(b.id, b.version, access)};
}

RenderGraph::RenderGraph(Extent outputExtent) {
    desc_.outputExtent = outputExtent;
}

void RenderGraph::reset(Extent outputExtent) {
    if (setupDepth_ > 0)
        throw GraphError("render graph: reset() inside a pass's setup");
    // The declarations stay where they are, to be reused in place by index.
    resourceCount_ = 0;
    passCount_ = 0;
    desc_.outputs.clear();
    // Textures checked against another extent are checked again.
    if (!(outputExtent == desc_.outputExtent))
        std::fill(checkedTexture_.begin(), checkedTexture_.end(), uint8_t(0));
    desc_.outputExtent = outputExtent;
    states_.clear();
    versionUndo_.clear();
    stagedWrites_.clear();
    execute_.clear();
    callables_.clear();
    imports_.clear();
    externalImages_.clear();
    externalBuffers_.clear();
}

void RenderGraph::setSparesAside() const {
    stageInPlaceBuilder();
    // Backwards, so that back() of the spares is the first to be reused.
    for (std::size_t i = desc_.resources.size(); i-- > resourceCount_;)
        spareResources_.push_back(std::move(desc_.resources[i]));
    desc_.resources.resize(resourceCount_);
    checkedTexture_.resize(resourceCount_);
    for (std::size_t i = desc_.passes.size(); i-- > passCount_;)
        sparePasses_.push_back(std::move(desc_.passes[i]));
    desc_.passes.resize(passCount_);
}

void RenderGraph::rollback(const Mark& mark) {
    unstageWrites(); // an outermost setup's own (a nested setup never has any)
    for (std::size_t i = versionUndo_.size(); i > mark.undo; --i) {
        const auto [id, old] = versionUndo_[i - 1];
        if (id < mark.resources)
            states_[id].latest = old;
    }
    versionUndo_.resize(mark.undo);
    // The dropped declarations stay in place as spares.
    resourceCount_ = mark.resources;
    states_.resize(mark.resources);
    if (imports_.size() > mark.resources)
        imports_.resize(mark.resources);
    passCount_ = mark.passes;
    execute_.resize(mark.passes);
    callables_.truncate(mark.callables);
    desc_.outputs.resize(mark.outputs);
}

PassDecl& RenderGraph::appendPass() const {
    if (sparePasses_.empty())
        return desc_.passes.emplace_back();
    PassDecl& p = desc_.passes.emplace_back(std::move(sparePasses_.back()));
    sparePasses_.pop_back();
    return p;
}

inline PassDecl& RenderGraph::nextPass() const {
    return desc_.passes.begin() + passCount_ < desc_.passes.end() ? desc_.passes[passCount_] : appendPass();
}

std::vector<AccessDecl>& RenderGraph::stagingList(std::size_t depth) const {
    while (staging_.size() <= depth)
        staging_.emplace_back();
    return *std::next(staging_.begin(), static_cast<std::ptrdiff_t>(depth));
}

void RenderGraph::stageInPlaceBuilder() const {
    // Only the outermost setup's builder can be in place (beginSetup).
    if (activeBuilders_.empty() || !activeBuilders_.front()->inPlace_)
        return;
    PassBuilder& outer = *activeBuilders_.front();
    std::vector<AccessDecl>& list = stagingList(0);
    list.assign(outer.accesses_->begin(), outer.accesses_->end());
    outer.accesses_ = &list;
    outer.inPlace_ = false;
}

void RenderGraph::beginSetupSlow(PassBuilder& builder) {
    builder.mark_ = {resourceCount_, passCount_, desc_.outputs.size(), versionUndo_.size(),
                     callables_.size()};
    if (setupDepth_ == 0) {
        builder.accesses_ = &nextPass().accesses;
        builder.inPlace_ = true;
    } else {
        // A nested pass is committed first, into the declaration the outer one was using,
        // and sees only committed versions.
        stageInPlaceBuilder();
        unstageWrites();
        builder.accesses_ = &stagingList(setupDepth_);
    }
    builder.accesses_->clear();
    ++setupDepth_;
    activeBuilders_.push_back(&builder);
}

void RenderGraph::endSetup(PassBuilder& builder, bool failed) {
    activeBuilders_.pop_back();
    --setupDepth_;
    if (failed) {
        rollback(builder.mark_);
        return;
    }
    if (passCount_ >= kInvalidId)
        tooManyPasses(builder.name_);
}

void RenderGraph::tooManyPasses(std::string_view name) {
    throw GraphError("render graph: too many passes (at '" + std::string(name) + "')");
}

void RenderGraph::unstageWrites() {
    for (std::size_t i = stagedWrites_.size(); i-- > 0;)
        states_[stagedWrites_[i].first].latest = stagedWrites_[i].second;
    stagedWrites_.clear();
}

uint32_t RenderGraph::committedLatest(ResourceId id) const {
    // The first record of `id` holds what it was before the running setup wrote it.
    for (const auto& [staged, committed] : stagedWrites_)
        if (staged == id)
            return committed;
    return states_[id].latest;
}

PassId RenderGraph::commitPassSlow(const PassBuilder& builder, uint32_t executeEntry) {
    // A nested pass's versions are undone with its outer pass if that one's setup throws.
    const bool nested = setupDepth_ > 0;
    for (const AccessDecl& a : *builder.accesses_) {
        if (!isWrite(a.access))
            continue;
        uint32_t& latest = states_[a.resource].latest;
        if (a.version + 1 > latest) {
            if (nested)
                versionUndo_.emplace_back(a.resource, latest);
            latest = a.version + 1;
        }
    }
    if (!nested) {
        versionUndo_.clear();
        stagedWrites_.clear(); // the loop raised them again (a desc() ended its in-place declaring)
    }
    static_assert(sizeof(PassDecl) == 72, "a new PassDecl field must be set here too");
    PassDecl& p = nextPass();
    if (!builder.inPlace_)
        p.accesses.assign(builder.accesses_->begin(),
                          builder.accesses_->end()); // within last frame's capacity
    detail::assignName(p.name, builder.name_);
    p.kind = builder.kind_;
    p.sideEffect = builder.sideEffect_;
    execute_.push_back(executeEntry);
    return static_cast<PassId>(passCount_++);
}

void RenderGraph::checkHandle(const char* what, ResourceKind kind, ResourceId id, uint32_t version) const {
    if (id == kInvalidId || id >= resourceCount_)
        throw GraphError(std::string("render graph: ") + what + " names a " + kindName(kind) +
                         " handle this graph did not create");
    const ResourceDecl& r = desc_.resources[id];
    if (r.kind != kind)
        throw GraphError(std::string("render graph: ") + what + " of resource '" + r.name + "': a " +
                         kindName(r.kind) + " used through a " + kindName(kind) + " handle");
    // A setup may mark what its own pass writes: staged versions count (and are rolled back
    // with the output if that setup throws).
    uint32_t latest = states_[id].latest;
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
