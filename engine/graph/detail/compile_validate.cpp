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
#include "graph/detail/name_bytes.h"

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

// Slots per resource (as many as its versions) and content rows per slot (as many as its
// mips), from a pass over the accesses. False: an access names an unknown resource or a
// version that cannot exist.
bool layoutVersions(const GraphDesc& desc, Workspace& ws, std::size_t& accessCount) {
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    // Versions count the writes before them, and each version past 0 needs a write of the
    // one before, so none can exceed the number of accesses.
    accessCount = 0;
    for (const PassDecl& pass : desc.passes)
        accessCount += pass.accesses.size();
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
// and if the counts differ it starts over with a fresh layout. The loops read raw pointers:
// a store through a uint8_t may alias anything, and would make the compiler reload every
// vector's data per access.
//
// With `compareNames`, the walk also compares the pass names with the last compile's
// (Workspace::passNameBytes), so the 72-byte PassDecls are read once per frame, not twice;
// `namesSame`: the walk reached every pass and all names were equal.
bool indexAccesses(const GraphDesc& desc, Workspace& ws, bool& contentDone, bool& namesSame,
                   bool compareNames, bool mayReuse = true) {
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    const std::size_t passCount = desc.passes.size();
    namesSame = false;
    // layoutValid: no resource's mips changed since (indexResources() clears it).
    const bool reuse = mayReuse && ws.layoutValid && index.versionBase.size() == resourceCount + 1;
    ws.layoutValid = false;
    // Versions past the number of accesses cannot exist. The walk counts the accesses, so
    // it tests against the last compile's count (its records); a version past that starts
    // over with the exact count, and a smaller count is checked on the records after.
    std::size_t counted = index.accesses.size();
    if (!reuse && !layoutVersions(desc, ws, counted))
        return false;
    const bool exactCount = !reuse;
    const std::size_t versionBound = counted;
    const uint32_t* const versionBase = index.versionBase.data();
    const uint32_t slots = versionBase[resourceCount];
    // One more: the slot after a resource's last version is the next resource's version 0
    // or this sentinel, never produced, so "was the next version written" needs no bound.
    index.producer.assign(slots + 1, kInvalidId);
    index.content.assign(ws.layoutContentSize, kInvalidId); // version 0: the initial content
    // The records grow on the way (the walk counts the accesses): as many as the capacity
    // holds to start with, the last compile's count for a frame of the same shape.
    index.accesses.resize(std::max(counted, index.accesses.capacity()));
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
    AccessRecord* records = index.accesses.data();
    AccessRecord* rec = records;
    AccessRecord* recordsEnd = records + index.accesses.size();
    const char* const lastNames = ws.passNameBytes.data();
    const uint32_t* const lastNameEnd = ws.passNameEnd.data();
    uint32_t nameBegin = 0;
    bool sameNames = compareNames;
    bool forward = true; // meaningful while `inOrder`
    bool inOrder = true;
    for (PassId p = 0; p < passCount; ++p) {
        const PassDecl& pass = desc.passes[p];
        if (sameNames) { // true all the way on a frame that repeats the last names
            const std::string& name = pass.name;
            sameNames = name.size() == lastNameEnd[p] - nameBegin &&
                        sameBytes(name.data(), lastNames + nameBegin, name.size());
            nameBegin = lastNameEnd[p];
        }
        // Room for the pass's records, tested in bytes: a record is smaller than an
        // AccessDecl, so this needs no division and is exact enough but near the end.
        if (reinterpret_cast<const char*>(pass.accesses.data() + pass.accesses.size()) -
                reinterpret_cast<const char*>(pass.accesses.data()) >
            reinterpret_cast<const char*>(recordsEnd) - reinterpret_cast<const char*>(rec))
            if (const std::size_t used = static_cast<std::size_t>(rec - records);
                used + pass.accesses.size() > index.accesses.size()) {
                index.accesses.resize(std::max(2 * index.accesses.size(), used + pass.accesses.size()));
                records = index.accesses.data();
                rec = records + used;
                recordsEnd = records + index.accesses.size();
            }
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
            if ((r >= resourceCount) | (a.version > versionBound)) // one branch, not two
                return r < resourceCount && !exactCount &&
                       indexAccesses(desc, ws, contentDone, namesSame, compareNames, false);
            const AccessClass::Kind& kind = kAccessClass.kinds[uint8_t(a.access)];
            const Workspace::AccessTarget& t = targets[r];
            if (a.version + 1 + (kind.flags[0][0] & kAccessWrite) > t.versions)
                return indexAccesses(desc, ws, contentDone, namesSame, compareNames,
                                     false); // the last layout is too small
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
    namesSame = sameNames;
    const auto accessCount = static_cast<uint32_t>(rec - records);
    if (accessCount < versionBound)
        for (const AccessRecord* done = records; done != rec; ++done)
            if (done->version > accessCount)
                return false; // a version no chain of writes reaches
    index.accesses.resize(accessCount);
    passBegin[passCount] = accessCount;
    // Every access fits the reused layout; it has no version too many if each resource's
    // last version is made by a write (else that write would need one more), or for a
    // resource of one version, if some access names it. A read of a last version nobody
    // writes also starts over: it is an error, which the fresh layout reports as before.
    if (reuse)
        for (ResourceId r = 0; r < resourceCount; ++r) {
            const uint32_t versions = versionBase[r + 1] - versionBase[r];
            if (versions == 1 ? lastPassOf[r] == kInvalidId
                              : versions > 1 && producer[versionBase[r + 1] - 1] == kInvalidId)
                return indexAccesses(desc, ws, contentDone, namesSame, compareNames,
                                     false); // the last layout is too large
        }
    ws.layoutValid = true;
    index.forward = forward;
    contentDone = inOrder;
    return true;
}

} // namespace

void validate(const GraphDesc& desc, Workspace& ws) {
    if (desc.outputExtent.width == 0 || desc.outputExtent.height == 0)
        fail("output extent is 0x0");
    indexResources(desc, ws);
    // The access walk reports nothing itself (reportFirstError() does, after the declaration
    // checks), so it may run first: on a frame whose pass names are the last compile's,
    // which were all different, it compares them on its way and no hashing is needed.
    const bool compareNames = ws.passNamesUnique && ws.passNameEnd.size() == desc.passes.size();
    if (!compareNames)
        checkPassNames(desc, ws);
    GraphIndex& index = ws.index;
    index.edges.clear();
    bool contentDone = false;
    bool namesSame = false;
    const bool indexed = indexAccesses(desc, ws, contentDone, namesSame, compareNames);
    if (compareNames && !namesSame)
        checkPassNames(desc, ws);
    checkHistoriesAndImports(desc, ws);
    for (const OutputDecl& o : desc.outputs) {
        if (o.resource >= desc.resources.size())
            reportFirstError(desc, ws);
        ws.facts[o.resource].output = true;
        ws.marked.push_back(o.resource); // indexResources() clears it next time
    }
    if (!indexed || (!contentDone && !trackContent(desc, ws)))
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
