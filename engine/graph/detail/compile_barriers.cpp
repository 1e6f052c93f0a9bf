// Phase 5: barrier plan. Tracks every subresource (per mip) through the ordered passes
// and emits, per pass, one batch of synchronization2 barriers: layout transitions, RAW,
// WAR and WAW hazards; then restores imported resources to their declared final state.
// Also derives attachment load/store ops from first and last use.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {
namespace {

using SubresourceState = SyncState;
using BufferState = SyncState;
using Use = MergedUse;

// Barrier needed before `use`, or nullopt; updates the state as if the use happened.
std::optional<ImageBarrier> transition(SubresourceState& s, const Use& use) {
    const bool layoutChange = s.layout != use.layout;
    ImageBarrier b;
    b.oldLayout = s.layout;
    b.newLayout = use.layout;
    b.dstStage = use.stage;
    b.dstAccess = use.access;
    if (!use.write && !layoutChange) {
        const bool covered =
            (s.readStages & use.stage) == use.stage && (s.readAccess & use.access) == use.access;
        const bool pending = s.writeStage != VK_PIPELINE_STAGE_2_NONE || s.writeAccess != VK_ACCESS_2_NONE;
        // Chain through earlier barriers (a layout transition may have been the last write).
        b.srcStage = s.writeStage | s.readStages;
        b.srcAccess = s.writeAccess;
        s.readStages |= use.stage;
        s.readAccess |= use.access;
        if (covered || !pending)
            return std::nullopt;
        return b;
    }
    b.srcStage = s.writeStage | s.readStages;
    b.srcAccess = s.writeAccess;
    s.layout = use.layout;
    if (use.write) {
        s.writeStage = use.stage;
        s.writeAccess = use.access & kWriteAccessBits;
        s.readStages = VK_PIPELINE_STAGE_2_NONE;
        s.readAccess = VK_ACCESS_2_NONE;
    } else {
        // A layout transition is a write, ordered before this barrier's destination stages
        // only: a later read in the same layout at another stage must wait for it, so
        // those stages join the pending write (which chains to the transition).
        s.writeStage |= use.stage;
        s.readStages = use.stage;
        s.readAccess = use.access;
    }
    return b;
}

bool sameBarrier(const ImageBarrier& a, const ImageBarrier& b) {
    return a.resource == b.resource && a.srcStage == b.srcStage && a.srcAccess == b.srcAccess &&
           a.dstStage == b.dstStage && a.dstAccess == b.dstAccess && a.oldLayout == b.oldLayout &&
           a.newLayout == b.newLayout;
}

// Adjacent mips with identical transitions become one barrier.
void appendMerged(std::vector<ImageBarrier>& out, const ImageBarrier& b) {
    if (!out.empty() && sameBarrier(out.back(), b) && out.back().baseMip + out.back().mipCount == b.baseMip) {
        ++out.back().mipCount;
        return;
    }
    out.push_back(b);
}

std::optional<BufferBarrier> bufferTransition(BufferState& s, const Use& use) {
    BufferBarrier b;
    b.dstStage = use.stage;
    b.dstAccess = use.access;
    if (!use.write) {
        const bool covered =
            (s.readStages & use.stage) == use.stage && (s.readAccess & use.access) == use.access;
        const bool pending = s.writeStage != VK_PIPELINE_STAGE_2_NONE;
        b.srcStage = s.writeStage | s.readStages;
        b.srcAccess = s.writeAccess;
        s.readStages |= use.stage;
        s.readAccess |= use.access;
        if (covered || !pending)
            return std::nullopt;
        return b;
    }
    const bool hazard = s.writeStage != VK_PIPELINE_STAGE_2_NONE || s.readStages != VK_PIPELINE_STAGE_2_NONE;
    b.srcStage = s.writeStage | s.readStages;
    b.srcAccess = s.writeAccess;
    s.writeStage = use.stage;
    s.writeAccess = use.access & kWriteAccessBits;
    s.readStages = VK_PIPELINE_STAGE_2_NONE;
    s.readAccess = VK_ACCESS_2_NONE;
    if (!hazard)
        return std::nullopt;
    return b;
}

// (resource, mip, producer) for every mip content that a kept pass reads: a write is
// stored only if some later reader, of any version, sees it (not only the next version).
void contentRead(const GraphDesc& desc, const GraphIndex& index, const CompiledGraph& graph,
                 std::vector<ContentUse>& used) {
    used.clear();
    for (const PassPlan& plan : graph.passes)
        for (const AccessDecl& a : desc.passes[plan.pass].accesses) {
            if (!needsContent(a))
                continue;
            const PassId* content = versionContent(index, a.resource, a.version);
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, index.mips[a.resource]); ++m)
                if (content[m] != kInvalidId && content[m] != plan.pass)
                    used.push_back({a.resource, m, content[m]});
        }
    std::sort(used.begin(), used.end());
}

template <class Key> Use& findOrAdd(std::vector<std::pair<Key, Use>>& uses, const Key& key) {
    for (auto& [k, u] : uses)
        if (k == key)
            return u;
    uses.push_back({key, Use{}});
    return uses.back().second;
}

} // namespace

void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph) {
    const GraphIndex& index = ws.index;
    // One state per buffer and per texture mip, in one flat array: a single-mip texture
    // (most of them) costs one entry, not a vector of its own.
    ws.stateOffset.resize(desc.resources.size() + 1);
    uint32_t stateCount = 0;
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        ws.stateOffset[r] = stateCount;
        stateCount += ws.facts[r].kind == ResourceKind::Texture ? graph.resources[r].mipLevels : 1;
    }
    ws.stateOffset[desc.resources.size()] = stateCount;
    ws.states.resize(stateCount);
    auto stateOf = [&](ResourceId r, uint32_t mip) -> SyncState& {
        return ws.states[ws.stateOffset[r] + mip];
    };
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        SyncState initial;
        if (res.imported) {
            initial.layout = res.importedState.initialLayout;
            initial.writeStage = res.importedState.initialStage;
            initial.writeAccess = res.importedState.initialAccess & kWriteAccessBits;
        } else if (res.historyOf != kInvalidId) {
            initial.layout = desc.resources[res.historyOf].historyLayout; // left so by the last frame
        } else if (res.hasHistory) {
            // Last frame this image was the history and was read; wait for that before reuse.
            initial.readStages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        }
        if (res.kind == ResourceKind::Buffer) {
            // A buffer starts with the import's pending write only (no layout, no history).
            SyncState buffer;
            if (res.imported) {
                buffer.writeStage = initial.writeStage;
                buffer.writeAccess = initial.writeAccess;
            }
            initial = buffer;
        }
        std::fill(ws.states.begin() + ws.stateOffset[r], ws.states.begin() + ws.stateOffset[r + 1], initial);
    }

    // Per pass, accesses merged per subresource (one pass, one state change); vectors,
    // reused across passes, because a pass touches few resources.
    auto& imageUses = ws.imageUses;
    auto& bufferUses = ws.bufferUses;
    contentRead(desc, index, graph, ws.contentRead);
    const std::vector<ContentUse>& read = ws.contentRead;
    for (PassPlan& passPlan : graph.passes) {
        const PassDecl& pass = desc.passes[passPlan.pass];
        imageUses.clear();
        bufferUses.clear();
        for (const AccessDecl& a : pass.accesses) {
            const ResourceKind kind = ws.facts[a.resource].kind;
            const AccessInfo& info = accessInfo(a.access, pass.kind, kind);
            if (kind == ResourceKind::Buffer) {
                Use& u = findOrAdd(bufferUses, a.resource);
                u.stage |= info.stage;
                u.access |= info.access;
                u.write |= info.write;
                continue;
            }
            const uint32_t mips = graph.resources[a.resource].mipLevels;
            const uint32_t end = a.range.mipCount == kAllMips ? mips : a.range.baseMip + a.range.mipCount;
            for (uint32_t m = a.range.baseMip; m < end; ++m) {
                Use& u = findOrAdd(imageUses, std::pair{a.resource, m});
                u.stage |= info.stage;
                u.access |= info.access;
                u.layout = info.layout;
                u.write |= info.write;
            }
        }
        std::sort(imageUses.begin(), imageUses.end(),
                  [](const auto& x, const auto& y) { return x.first < y.first; });
        for (const auto& [key, use] : imageUses) {
            if (auto b = transition(stateOf(key.first, key.second), use)) {
                b->resource = key.first;
                b->baseMip = key.second;
                b->mipCount = 1;
                appendMerged(passPlan.barriers.images, *b);
            }
        }
        for (const auto& [r, use] : bufferUses)
            if (auto b = bufferTransition(stateOf(r, 0), use)) {
                b->resource = r;
                passPlan.barriers.buffers.push_back(*b);
            }

        // Attachments: load what earlier passes wrote, clear or discard otherwise; store only
        // what someone reads later or what leaves the graph.
        for (const AccessDecl& a : pass.accesses) {
            if (!isAttachment(a.access))
                continue;
            const ResourceFacts& res = ws.facts[a.resource];
            AttachmentPlan att;
            att.resource = a.resource;
            att.mip = a.range.baseMip;
            att.depth = a.access != Access::ColorAttachment;
            att.layout = accessInfo(a.access, pass.kind, res.kind).layout;
            // Per mip: at version > 0 the mip may still hold nothing (only other mips written).
            const bool hasContent =
                versionContent(index, a.resource, a.version)[att.mip] != kInvalidId || res.initialContent;
            if (a.clear) {
                att.load = VK_ATTACHMENT_LOAD_OP_CLEAR;
                att.clear = *a.clear;
            } else {
                att.load = hasContent ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
            }
            if (a.access == Access::DepthRead) {
                att.store = VK_ATTACHMENT_STORE_OP_NONE;
            } else {
                const bool leaves = res.imported || res.hasHistory || res.output;
                att.store = leaves || std::binary_search(read.begin(), read.end(),
                                                         ContentUse{a.resource, att.mip, passPlan.pass})
                                ? VK_ATTACHMENT_STORE_OP_STORE
                                : VK_ATTACHMENT_STORE_OP_DONT_CARE;
            }
            const Extent& e = graph.resources[a.resource].extent;
            passPlan.renderExtent = {std::max(1u, e.width >> att.mip), std::max(1u, e.height >> att.mip)};
            passPlan.attachments.push_back(att);
        }
    }

    // Leave imported resources as declared, and history for the next frame to read.
    graph.finalBarriers.images.clear();
    graph.finalBarriers.buffers.clear();
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        Use final;
        if (res.imported && res.importedState.finalLayout != VK_IMAGE_LAYOUT_UNDEFINED) {
            final.layout = res.importedState.finalLayout;
            final.stage = res.importedState.finalStage;
            final.access = res.importedState.finalAccess;
        } else if (res.imported) {
            // Left in its last layout, but the declared next user still waits for the
            // graph's writes (final.layout UNDEFINED: per mip, keep the layout it has).
            final.stage = res.importedState.finalStage;
            final.access = res.importedState.finalAccess;
        } else if ((res.hasHistory || res.historyOf != kInvalidId) && graph.resources[r].used) {
            // Both images of a pair end in the history layout: either may be next frame's
            // `previous` (the executor swaps them only after a frame that wrote `current`).
            final.layout = (res.hasHistory ? res : desc.resources[res.historyOf]).historyLayout;
            final.stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
            final.access = VK_ACCESS_2_MEMORY_READ_BIT;
        } else {
            continue;
        }
        if (res.kind == ResourceKind::Buffer) {
            BufferState& s = stateOf(r, 0);
            if (s.writeStage != VK_PIPELINE_STAGE_2_NONE && graph.resources[r].used)
                graph.finalBarriers.buffers.push_back(
                    {r, s.writeStage | s.readStages, s.writeAccess, final.stage, final.access});
            continue;
        }
        for (uint32_t m = 0; m < ws.stateOffset[r + 1] - ws.stateOffset[r]; ++m) {
            SubresourceState& s = stateOf(r, m);
            const bool pendingWrite = s.writeStage != VK_PIPELINE_STAGE_2_NONE;
            const VkImageLayout target = final.layout == VK_IMAGE_LAYOUT_UNDEFINED ? s.layout : final.layout;
            if (s.layout == target && (!pendingWrite || !graph.resources[r].used))
                continue;
            ImageBarrier b;
            b.resource = r;
            b.baseMip = m;
            b.srcStage = s.writeStage | s.readStages;
            b.srcAccess = s.writeAccess;
            b.dstStage = final.stage;
            b.dstAccess = final.access;
            b.oldLayout = s.layout;
            b.newLayout = target;
            appendMerged(graph.finalBarriers.images, b);
        }
    }
}

} // namespace glint::graph::detail
