// Phase 1b: content per mip. Which pass's write each version holds in each mip, and the
// checks that need it: reads of content nobody produced. A write covers only the mips it
// names, so clearing mip 1 keeps mip 0's producer (and keeps it alive through culling).
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {

// validate()'s access loop computes the content itself while every write comes after the
// write of the version it overwrites; otherwise it calls this. From the records: the mips
// each version's write covers, the last reader of each version and the mips reads need;
// then one walk per resource over its versions (consecutive slots, consecutive content
// rows), each row from the one before. On the way, GraphIndex::forward: producer -> reader,
// each version's writer -> the next writer, and each reader -> the next writer go to
// later-declared passes (the per-mip producers are older producers of the chain, so they
// come before the reader's version producer whenever the chain goes forward).
bool trackContent(const GraphDesc& desc, Workspace& ws) {
    GraphIndex& index = ws.index;
    const std::size_t slots = index.contentBegin.size();
    ws.lastReader.assign(slots, 0);
    ws.mipMarks.assign(index.content.size(), 0);
    const PassId* const producer = index.producer.data();
    const uint32_t* const versionBase = index.versionBase.data();
    const uint32_t* const contentBegin = index.contentBegin.data();
    uint32_t* const lastReader = ws.lastReader.data();
    uint8_t* const marks = ws.mipMarks.data();
    PassId* const content = index.content.data();
    bool forward = true;
    const AccessRecord* rec = index.accesses.data();
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessRecord* end = index.accesses.data() + index.passBegin[p + 1]; rec != end; ++rec) {
            uint8_t* const mark = marks + contentBegin[rec->slot];
            if (rec->flags & kAccessWrite)
                for (uint32_t m = rec->mipBegin; m < rec->mipEnd; ++m)
                    mark[m] |= kMipCovered;
            if (!(rec->flags & kAccessNeedsContent))
                continue;
            const PassId made = producer[rec->slot];
            if ((rec->version > 0 && made == kInvalidId) || made == p)
                return false; // nobody writes the version, or the pass reads its own output
            forward &= made == kInvalidId || made < p;
            lastReader[rec->slot] = p + 1;
            if ((rec->flags & kAccessReadsContent) &&
                !(ws.resourceFlags[rec->resource] & kResourceInitialContent))
                for (uint32_t m = rec->mipBegin; m < rec->mipEnd; ++m)
                    mark[m] |= kMipMustExist;
        }
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const uint32_t base = versionBase[r];
        const uint32_t end = versionBase[r + 1];
        if (base == end)
            continue;
        const uint32_t mips = index.mips[r];
        PassId* row = content + contentBegin[base];
        const uint8_t* mark = marks + contentBegin[base];
        for (uint32_t m = 0; m < mips; ++m)
            if (mark[m] & kMipMustExist)
                return false; // version 0 holds no write: a read of it needs initial content
        if (mips == 1)
            row[0] = kInvalidId;
        else
            for (uint32_t m = 0; m < mips; ++m)
                row[m] = kInvalidId;
        uint32_t pendingReader = lastReader[base]; // 1 + the last reader since the last writer
        PassId lastWriter = kInvalidId;
        for (uint32_t s = base + 1; s < end; ++s) {
            const PassId writer = producer[s];
            if (writer == kInvalidId) {
                if (lastReader[s] != 0)
                    return false; // a read of a version that no pass writes
            } else {
                forward &= (lastWriter == kInvalidId || lastWriter <= writer) && pendingReader <= writer + 1;
                pendingReader = 0;
                lastWriter = writer;
            }
            pendingReader = std::max(pendingReader, lastReader[s]);
            PassId* const next = row + mips;
            const uint8_t* const nextMark = mark + mips;
            if (mips == 1) {
                next[0] = (mark[0] & kMipCovered) ? writer : row[0];
                if ((nextMark[0] & kMipMustExist) && next[0] == kInvalidId)
                    return false;
            } else
                for (uint32_t m = 0; m < mips; ++m) {
                    next[m] = (mark[m] & kMipCovered) ? writer : row[m];
                    if ((nextMark[m] & kMipMustExist) && next[m] == kInvalidId)
                        return false; // a read of a mip no earlier pass writes
                }
            row = next;
            mark = nextMark;
        }
    }
    index.forward = forward;
    return true;
}

} // namespace glint::graph::detail
