// Phase 1: validate. Builds the version index and the per-access records, and rejects
// graphs that cannot run, with messages that name the pass and the resource.
//
// Every frame runs this, so the checks after the declaration checks are cheap detectors
// over flat arrays (a bit mask per resource for the access kinds its format allows, one
// record per access); when one fires, reportFirstError() (compile_validate_errors.cpp)
// runs the checks one by one in their documented order and throws the first failure, so
// the message and which error comes first do not depend on how this file is arranged.
#include "gpu/format.h"
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace glint::graph::detail {

std::string passLabel(const GraphDesc& desc, PassId pass) {
    return "pass '" + desc.passes[pass].name + "'";
}

std::string resourceLabel(const GraphDesc& desc, ResourceId resource) {
    return "resource '" + desc.resources[resource].name + "'";
}

namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

// Two accesses of one pass to the same texture mips in different layouts (records [first, end)).
bool layoutsClash(const AccessRecord* first, const AccessRecord* end, PassKind kind) {
    for (const AccessRecord* a = first; a != end; ++a)
        for (const AccessRecord* b = first; b != a; ++b)
            if ((a->flags & kAccessTexture) && b->resource == a->resource && a->mipBegin < b->mipEnd &&
                b->mipBegin < a->mipEnd &&
                accessInfo(a->access, kind, ResourceKind::Texture).layout !=
                    accessInfo(b->access, kind, ResourceKind::Texture).layout)
                return true;
    return false;
}

// What an Access value implies, one table load per access instead of chains of
// comparisons: its AccessFlag bits (flags[version > 0][has a clear value], from the inline
// predicates: kAccessNeedsContent depends on both) and its bit in the allowed-access masks.
struct AccessClass {
    struct Kind {
        uint8_t flags[2][2];
        uint8_t bit;
    };
    Kind kinds[256];
};
AccessClass makeAccessClass() {
    AccessClass c{};
    for (unsigned i = 0; i < 256; ++i) {
        AccessDecl a;
        a.access = static_cast<Access>(i);
        AccessClass::Kind& k = c.kinds[i];
        for (const uint32_t later : {0u, 1u})
            for (const bool clear : {false, true}) {
                a.version = later;
                a.clear = clear ? std::optional<ClearValue>(ClearValue{}) : std::nullopt;
                k.flags[later][clear] = static_cast<uint8_t>(
                    (isWrite(a.access) ? kAccessWrite : 0) | (needsContent(a) ? kAccessNeedsContent : 0) |
                    (readsContent(a) ? kAccessReadsContent : 0) |
                    (isAttachment(a.access) ? kAccessAttachment : 0) | (clear ? kAccessClear : 0));
            }
        k.bit = static_cast<uint8_t>(accessBit(a.access));
    }
    return c;
}
const AccessClass kAccessClass = makeAccessClass(); // from the inline predicates, once

// The version slots, the access records, each version's producer and, while the writes
// come in version order (the usual case), each version's per-mip content and the reads'
// content checks on the way. False: some check of reportFirstError() fails (nothing is
// thrown here). `contentDone` false: a write came before the write of the version it
// overwrites, so trackContent() must compute and check the content from the records. The
// loops read raw pointers: a store through a uint8_t may alias anything, and would make the
// compiler reload every vector's data per access.
// Slots per resource (as many as its versions) and content rows per slot (as many as its
// mips), from a pass over the accesses. False: an access names an unknown resource or a
// version that cannot exist.
bool layoutVersions(const GraphDesc& desc, Workspace& ws, std::size_t accessCount) {
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    index.versionBase.assign(resourceCount + 1, 0);
    uint32_t* const versionBase = index.versionBase.data();
    for (const PassDecl& pass : desc.passes)
        for (const AccessDecl& a : pass.accesses) {
            if ((a.resource >= resourceCount) | (a.version > accessCount)) // one branch, not two
                return false;
            const uint32_t count =
                a.version + 1 + (kAccessClass.kinds[uint8_t(a.access)].flags[0][0] & kAccessWrite);
            versionBase[a.resource] = std::max(versionBase[a.resource], count);
        }
    uint32_t slots = 0;
    Workspace::AccessTarget* const targets = ws.targets.data();
    for (ResourceId r = 0; r < resourceCount; ++r) {
        targets[r].versions = versionBase[r];
        targets[r].versionBase = slots;
        slots += std::exchange(versionBase[r], slots);
    }
    versionBase[resourceCount] = slots;
    index.contentBegin.resize(slots);
    const uint32_t* const mips = index.mips.data();
    uint32_t* const contentBegin = index.contentBegin.data();
    uint32_t contentSize = 0;
    for (ResourceId r = 0; r < resourceCount; ++r)
        for (uint32_t s = versionBase[r]; s < versionBase[r + 1]; ++s) {
            contentBegin[s] = contentSize;
            contentSize += mips[r];
        }
    ws.layoutContentSize = contentSize;
    return true;
}

// The version slots, the access records, each version's producer and, while the writes
// come in version order (the usual case), each version's per-mip content and the reads'
// content checks on the way. False: some check of reportFirstError() fails (nothing is
// thrown here). `contentDone` false: a write came before the write of the version it
// overwrites, so trackContent() must compute and check the content from the records.
//
// The slot layout of the last compile is used again when the mips are the same (frames
// repeat their shape): the loop checks that every access fits it and counts the versions,
// and if the counts differ it starts over with a fresh layout.
bool indexAccesses(const GraphDesc& desc, Workspace& ws, bool& contentDone, bool mayReuse = true) {
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    const std::size_t passCount = desc.passes.size();
    // Versions count the writes before them, and each version past 0 needs a write of the
    // one before, so none can exceed the number of accesses (counted by checkDeclarations()).
    const std::size_t accessCount = ws.accessCount;
    // layoutValid: no resource's mips changed since (indexResources() clears it).
    const bool reuse = mayReuse && ws.layoutValid && index.versionBase.size() == resourceCount + 1;
    ws.layoutValid = false;
    if (!reuse && !layoutVersions(desc, ws, accessCount))
        return false;
    const uint32_t* const versionBase = index.versionBase.data();
    const uint32_t slots = versionBase[resourceCount];
    // One more: the slot after a resource's last version is the next resource's version 0
    // or this sentinel, never produced, so "was the next version written" needs no bound.
    index.producer.assign(slots + 1, kInvalidId);
    index.content.assign(ws.layoutContentSize, kInvalidId); // version 0: the initial content
    index.accesses.resize(accessCount);
    index.passBegin.resize(passCount + 1);
    index.passRoot.resize(passCount);
    ws.lastPassOf.assign(resourceCount, kInvalidId);

    const Workspace::AccessTarget* const targets = ws.targets.data();
    const Extent* const extents = index.extents.data();
    const uint32_t* const contentBegin = index.contentBegin.data();
    PassId* const producer = index.producer.data();
    PassId* const content = index.content.data();
    PassId* const lastPassOf = ws.lastPassOf.data();
    uint32_t* const passBegin = index.passBegin.data();
    uint8_t* const passRoot = index.passRoot.data();
    AccessRecord* const records = index.accesses.data();
    AccessRecord* rec = records;
    bool forward = true; // meaningful while `inOrder`
    bool inOrder = true;
    for (PassId p = 0; p < passCount; ++p) {
        const PassDecl& pass = desc.passes[p];
        passBegin[p] = static_cast<uint32_t>(rec - records);
        const uint16_t passAllowed = pass.kind == PassKind::Graphics ? 0xFFFF : ~kAttachmentAccesses;
        const auto passKind = static_cast<uint8_t>(pass.kind);
        AccessRecord* const first = rec;
        bool root = pass.sideEffect;
        bool sameTexture = false; // two accesses of this pass to one texture: compare their layouts
        bool anyAttachment = false;
        Extent attachmentExtent;
        for (const AccessDecl& a : pass.accesses) {
            const ResourceId r = a.resource;
            if ((r >= resourceCount) | (a.version > accessCount)) // one branch, not two
                return false;
            const AccessClass::Kind& kind = kAccessClass.kinds[uint8_t(a.access)];
            const Workspace::AccessTarget& t = targets[r];
            if (a.version + 1 + (kind.flags[0][0] & kAccessWrite) > t.versions)
                return indexAccesses(desc, ws, contentDone, false); // the last layout is too small
            if (!((t.allowed & passAllowed) >> kind.bit & 1))
                return false;
            const uint8_t res = t.flags;
            uint8_t flags = kind.flags[0][0];
            if (a.version > 0)
                flags = kind.flags[1][a.clear.has_value()];
            if (res & kResourceUsageLimited) {
                const VkImageUsageFlags usage = ws.importUsage[r];
                const VkImageUsageFlags needed =
                    accessInfo(a.access, pass.kind, ResourceKind::Texture).imageUsage;
                if ((usage & needed) != needed)
                    return false;
            }
            uint32_t begin = a.range.baseMip;
            uint32_t end;
            if (res & kResourceTexture) {
                const uint32_t count = t.mips;
                if (begin >= count || (a.range.mipCount != kAllMips && begin + a.range.mipCount > count))
                    return false;
                end = std::max(begin, mipEnd(a, count)); // a wrapped count names nothing
                sameTexture |= lastPassOf[r] == p;
                if (flags & kAccessAttachment) {
                    if (a.range.mipCount != 1 && count > 1)
                        return false;
                    const Extent e{std::max(1u, extents[r].width >> begin),
                                   std::max(1u, extents[r].height >> begin)};
                    if (anyAttachment && !(attachmentExtent == e))
                        return false;
                    anyAttachment = true;
                    attachmentExtent = e;
                }
                flags |= kAccessTexture;
            } else {
                end = std::min(mipEnd(a, 1), 1u); // a buffer has mip 0 only
                begin = std::min(begin, end);
            }
            lastPassOf[r] = p;
            if (a.clear)
                flags |= kAccessClear;
            const uint32_t slot = t.versionBase + a.version;
            rec->resource = r;
            rec->version = a.version;
            rec->slot = slot;
            rec->mipBegin = begin;
            rec->mipEnd = end;
            rec->access = a.access;
            rec->passKind = passKind;
            rec->flags = flags;
            rec->unused = 0;
            ++rec;
            if (flags & kAccessNeedsContent) {
                const PassId made = producer[slot];
                if (made == p)
                    return false; // the pass reads its own output
                if (a.version > 0 && made == kInvalidId)
                    inOrder = false; // written by a later-declared pass (or by none: an error)
                // Read after write from an earlier pass; the version not yet overwritten by
                // another earlier pass (write after read would go backwards).
                const PassId overwriter = producer[slot + 1];
                forward &= overwriter == kInvalidId || overwriter == p;
                if (inOrder && (flags & kAccessReadsContent) && !(res & kResourceInitialContent)) {
                    const PassId* mipContent = content + contentBegin[slot];
                    for (uint32_t m = begin; m < end; ++m)
                        if (mipContent[m] == kInvalidId)
                            return false; // a read of content no earlier pass wrote
                }
            }
            if (flags & kAccessWrite) {
                PassId& made = producer[slot + 1];
                if (made != kInvalidId && made != p)
                    return false; // two passes write one version
                PassId* const next = content + contentBegin[slot + 1];
                if (made == kInvalidId) {
                    made = p;
                    const PassId before = producer[slot];
                    // The content this write keeps is final only if the version it overwrites
                    // was written by an earlier pass (version 0: the initial content).
                    if (a.version > 0 && (before == kInvalidId || before == p))
                        inOrder = false;
                    const PassId* const kept = content + contentBegin[slot];
                    for (uint32_t m = 0; m < t.mips; ++m)
                        next[m] = kept[m];
                }
                for (uint32_t m = begin; m < end; ++m)
                    next[m] = p;
                root |= (res & kResourceRoot) != 0;
            }
        }
        passRoot[p] = root;
        if (sameTexture && layoutsClash(first, rec, pass.kind))
            return false;
    }
    passBegin[passCount] = static_cast<uint32_t>(accessCount);
    // Every access fits the reused layout; it has no version too many if each resource's
    // last version is made by a write (else that write would need one more), or for a
    // resource of one version, if some access names it. A read of a last version nobody
    // writes also starts over: it is an error, which the fresh layout reports as before.
    if (reuse)
        for (ResourceId r = 0; r < resourceCount; ++r) {
            const uint32_t versions = versionBase[r + 1] - versionBase[r];
            if (versions == 1 ? lastPassOf[r] == kInvalidId
                              : versions > 1 && producer[versionBase[r + 1] - 1] == kInvalidId)
                return indexAccesses(desc, ws, contentDone, false); // the last layout is too large
        }
    ws.layoutValid = true;
    index.forward = forward;
    contentDone = inOrder;
    return true;
}

std::string describeCycle(const GraphDesc& desc, const EdgeLists& edges,
                          const std::vector<uint8_t>& remaining) {
    // After Kahn's algorithm every remaining pass still has a remaining predecessor (else
    // its in-degree would have reached 0), but it may have no remaining successor (a pass
    // downstream of a cycle). So walk predecessors: the walk must close a real cycle.
    std::vector<PassId> predecessor(desc.passes.size(), kInvalidId);
    for (PassId from = 0; from < edges.rows(); ++from)
        if (remaining[from])
            for (const PassId* to = edges.rowBegin(from); to != edges.rowEnd(from); ++to)
                if (remaining[*to] && predecessor[*to] == kInvalidId)
                    predecessor[*to] = from;
    PassId node = 0;
    while (!remaining[node])
        ++node;
    std::vector<int> seenAt(desc.passes.size(), -1);
    std::vector<PassId> path;
    while (seenAt[node] < 0) {
        seenAt[node] = static_cast<int>(path.size());
        path.push_back(node);
        node = predecessor[node];
    }
    // path[seenAt[node]..] walks the cycle backwards; print it in execution direction.
    std::vector<PassId> cycle(path.begin() + seenAt[node], path.end());
    std::reverse(cycle.begin(), cycle.end());
    // Start at the first declared pass of the cycle, so the message is stable.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string text;
    for (PassId p : cycle)
        text += "'" + desc.passes[p].name + "' -> ";
    return text + "'" + desc.passes[cycle.front()].name + "'";
}

// Cycles. Versioned handles do not prevent them: a pass that reads an old version of one
// resource while its producer reads what that pass writes closes a loop. Only a graph with
// an edge to an earlier-declared pass can have one.
void checkCycles(const GraphDesc& desc, Workspace& ws) {
    const std::size_t passCount = desc.passes.size();
    dependencyEdges(desc, ws.index, ws, ws.index.edges);
    const EdgeLists& edges = ws.index.edges;
    ws.indegree.assign(passCount, 0);
    for (const PassId to : edges.to)
        ++ws.indegree[to];
    ws.ready.clear();
    for (PassId p = 0; p < passCount; ++p)
        if (ws.indegree[p] == 0)
            ws.ready.push_back(p);
    ws.remaining.assign(passCount, 1);
    std::size_t done = 0;
    while (!ws.ready.empty()) {
        const PassId p = ws.ready.back();
        ws.ready.pop_back();
        ws.remaining[p] = 0;
        ++done;
        for (const PassId* to = edges.rowBegin(p); to != edges.rowEnd(p); ++to)
            if (--ws.indegree[*to] == 0)
                ws.ready.push_back(*to);
    }
    if (done != passCount)
        fail("cycle detected: " + describeCycle(desc, edges, ws.remaining));
}

} // namespace

void validate(const GraphDesc& desc, Workspace& ws) {
    if (desc.outputExtent.width == 0 || desc.outputExtent.height == 0)
        fail("output extent is 0x0");
    indexResources(desc, ws);
    checkDeclarations(desc, ws);
    GraphIndex& index = ws.index;
    index.edges.clear();
    for (const OutputDecl& o : desc.outputs) {
        if (o.resource >= desc.resources.size())
            reportFirstError(desc, ws);
        ws.facts[o.resource].output = true;
        ws.marked.push_back(o.resource); // indexResources() clears it next time
    }
    bool contentDone = false;
    if (!indexAccesses(desc, ws, contentDone) || (!contentDone && !trackContent(desc, ws)))
        reportFirstError(desc, ws);
    for (const OutputDecl& o : desc.outputs) {
        bool written = false;
        for (uint32_t s = index.versionBase[o.resource]; s < index.versionBase[o.resource + 1]; ++s)
            written |= index.producer[s] != kInvalidId;
        if (!written)
            reportFirstError(desc, ws);
    }
    if (!index.forward)
        checkCycles(desc, ws);
}

} // namespace glint::graph::detail
