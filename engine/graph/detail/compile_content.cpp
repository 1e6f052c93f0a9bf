// Phase 1b: content per mip. Which pass's write each version holds in each mip, and the
// checks that need it: reads of content nobody produced, a pass reading its own output.
// A write covers only the mips it names, so clearing mip 1 keeps mip 0's producer (and
// keeps it alive through culling).
#include "graph/detail/compile_phases.h"

namespace glint::graph::detail {
namespace {

// Whether `from` -> `to` is no edge or one to a later-declared pass (kInvalidId: none).
inline bool forwardFrom(PassId from, PassId to) {
    return from == kInvalidId || from <= to;
}

} // namespace

bool hasInitialContent(const ResourceDecl& r) {
    return (r.imported && r.importedState.hasContent) || r.historyOf != kInvalidId;
}

bool trackContent(const GraphDesc& desc, Workspace& ws) {
    GraphIndex& index = ws.index;
    const std::vector<PassId>& producer = index.producer;
    ws.nextWriter.resize(producer.size());
    // Each resource's versions are consecutive slots with consecutive content rows: one flat
    // walk per resource, each row from the one before and the mips its write covered.
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const uint32_t base = index.versionBase[r];
        const uint32_t end = index.versionBase[r + 1];
        if (base == end)
            continue;
        const uint32_t mips = index.mips[r];
        PassId* row = index.content.data() + index.contentBegin[base];
        const uint8_t* covered = ws.overwritten.data() + index.contentBegin[base];
        for (uint32_t m = 0; m < mips; ++m)
            row[m] = kInvalidId;
        for (uint32_t s = base + 1; s < end; ++s, row += mips, covered += mips) {
            const PassId writer = producer[s];
            for (uint32_t m = 0; m < mips; ++m)
                row[mips + m] = covered[m] ? writer : row[m];
        }
        // The next writer of each version: the producer of the first later version that has
        // one (versions without a producer are left by clears that skip them).
        PassId next = kInvalidId;
        for (uint32_t s = end; s-- > base;) {
            ws.nextWriter[s] = next;
            if (producer[s] != kInvalidId)
                next = producer[s];
        }
    }
    // The checks, and on the way whether every dependency edge (dependencyEdges()) goes to a
    // later-declared pass: producer -> user, reader -> next writer, per-mip producer -> user.
    bool forward = true;
    const std::size_t passCount = desc.passes.size();
    const AccessRecord* rec = index.accesses.data();
    for (PassId p = 0; p < passCount; ++p)
        for (const AccessRecord* end = index.accesses.data() + index.passBegin[p + 1]; rec != end; ++rec) {
            const PassId made = producer[rec->slot];
            if (rec->flags & kAccessWrite)
                forward &= forwardFrom(made, p) && ws.nextWriter[rec->slot + 1] >= p;
            if (!(rec->flags & kAccessNeedsContent))
                continue;
            if ((rec->version > 0 && made == kInvalidId) || made == p)
                return false; // nobody writes the version, or the pass reads its own output
            forward &= forwardFrom(made, p) && ws.nextWriter[rec->slot] >= p;
            const PassId* content = index.content.data() + index.contentBegin[rec->slot];
            const bool mustExist =
                (rec->flags & kAccessReadsContent) && !ws.facts[rec->resource].initialContent;
            for (uint32_t m = rec->mipBegin; m < rec->mipEnd; ++m) {
                if (mustExist && content[m] == kInvalidId)
                    return false; // a read of a mip nobody wrote
                forward &= forwardFrom(content[m], p);
            }
        }
    index.forward = forward;
    return true;
}

} // namespace glint::graph::detail
