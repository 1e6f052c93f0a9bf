// Dependency edges between passes, from validate()'s access records. Only a graph with an
// edge to an earlier-declared pass needs them (GraphIndex::forward says when): validate()
// for its cycle check, order() for Kahn's algorithm.
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {
namespace {

// Rows from (from, to) pairs: a counting sort by `from`, then each row sorted, duplicates
// dropped (a pass reading two resources of one producer gives that edge twice).
void buildRows(std::size_t passCount, const std::vector<std::pair<PassId, PassId>>& pairs, Workspace& ws,
               EdgeLists& edges) {
    std::vector<uint32_t>& begin = edges.begin;
    begin.assign(passCount + 1, 0);
    for (const auto& [from, to] : pairs)
        ++begin[from + 1];
    for (std::size_t p = 0; p < passCount; ++p)
        begin[p + 1] += begin[p];
    std::vector<PassId>& cursor = ws.work;
    cursor.assign(begin.begin(), begin.end() - 1);
    edges.to.resize(pairs.size());
    for (const auto& [from, to] : pairs)
        edges.to[cursor[from]++] = to;
    uint32_t kept = 0;
    for (std::size_t p = 0; p < passCount; ++p) {
        PassId* const row = edges.to.data() + begin[p];
        PassId* const rowEnd = edges.to.data() + begin[p + 1];
        // Rows of 0 or 1 edges are sorted already (and row + 1 could step past the end, or
        // off a null data() when no pass has an edge); most rows have a few edges, sorted
        // without an introsort call.
        if (rowEnd - row > 16)
            std::sort(row, rowEnd);
        else if (rowEnd - row > 1)
            for (PassId* i = row + 1; i < rowEnd; ++i)
                for (PassId* j = i; j > row && j[-1] > j[0]; --j)
                    std::swap(j[-1], j[0]);
        begin[p] = kept;
        for (const PassId* i = row; i != rowEnd; ++i)
            if (i == row || *i != i[-1])
                edges.to[kept++] = *i; // kept <= i: moves left only
    }
    begin[passCount] = kept;
    edges.to.resize(kept);
}

// Per slot: the first later version's producer that survives culling (kInvalidId: none).
template <bool kAnyCulled>
void nextWriters(const GraphIndex& index, const std::vector<bool>* culled, std::vector<PassId>& next) {
    next.resize(index.producer.size());
    for (std::size_t r = 0; r + 1 < index.versionBase.size(); ++r) {
        PassId writer = kInvalidId;
        for (uint32_t s = index.versionBase[r + 1]; s-- > index.versionBase[r];) {
            next[s] = writer;
            const PassId p = index.producer[s];
            if (p != kInvalidId && !(kAnyCulled && (*culled)[p]))
                writer = p;
        }
    }
}

// kAnyCulled false: validate()'s build, where nothing is culled yet; the culled tests drop
// out at compile time.
template <bool kAnyCulled>
void buildEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>* culledPasses,
                Workspace& ws, EdgeLists& edges) {
    auto culled = [&](PassId p) {
        if constexpr (kAnyCulled)
            return bool((*culledPasses)[p]);
        else
            return false;
    };
    std::vector<PassId>& nextWriter = ws.nextSurvivor;
    nextWriters<kAnyCulled>(index, culledPasses, nextWriter);
    auto& pairs = ws.edgePairs;
    pairs.clear();
    auto add = [&](PassId from, PassId to) {
        if (from != kInvalidId && to != kInvalidId && from != to && !culled(from) && !culled(to))
            pairs.emplace_back(from, to);
    };
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        if (culled(p))
            continue;
        for (uint32_t i = index.passBegin[p]; i < index.passBegin[p + 1]; ++i) {
            const AccessRecord& a = index.accesses[i];
            const PassId producer = index.producer[a.slot];
            if (a.flags & kAccessNeedsContent) {
                add(producer, p);           // read after write
                add(p, nextWriter[a.slot]); // write after read, past culled writers
                // Per mip: a reader waits for the producer of each mip it reads, which may be
                // older than its version's producer (single-mip writes in between).
                const PassId* content = index.content.data() + index.contentBegin[a.slot];
                PassId last = kInvalidId;
                for (uint32_t m = a.mipBegin; m < a.mipEnd; ++m)
                    if (const PassId writer = content[m]; writer != last) {
                        last = writer;
                        if (writer != producer)
                            add(writer, p);
                    }
            }
            if (a.flags & kAccessWrite) {
                add(producer, p);               // write after write
                add(p, nextWriter[a.slot + 1]); // ... through culled writers too
            }
        }
    }
    buildRows(desc.passes.size(), pairs, ws, edges);
}

} // namespace

void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled,
                     Workspace& ws, EdgeLists& edges) {
    buildEdges<true>(desc, index, &culled, ws, edges);
}

void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, Workspace& ws, EdgeLists& edges) {
    buildEdges<false>(desc, index, nullptr, ws, edges);
}

std::size_t edgeCount(const EdgeLists& edges) {
    return edges.to.size();
}

// The edges between surviving passes, from validate()'s edges (built with nothing culled)
// instead of a second build. They differ only where a culled pass overwrote a version:
// validate()'s write-after-read and write-after-write edges then end at that culled
// writer, and here they go on to the next surviving writer. Every other edge between two
// survivors is the same in both, so filtering validate()'s lists and adding those few gives
// exactly what dependencyEdges(culled) would.
void survivorEdges(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled) {
    const GraphIndex& index = ws.index;
    const EdgeLists& full = index.edges;
    auto& pairs = ws.edgePairs;
    pairs.clear();
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p])
            for (const PassId* to = full.rowBegin(p); to != full.rowEnd(p); ++to)
                if (!culled[*to])
                    pairs.emplace_back(p, *to);
    std::vector<PassId>& nextAny = ws.nextWriter; // nothing culled, as in validate()'s edges
    nextWriters<false>(index, nullptr, nextAny);
    std::vector<PassId>& next = ws.nextSurvivor;
    nextWriters<true>(index, &culled, next);
    auto add = [&](PassId from, PassId to) {
        if (to != kInvalidId && from != to && !culled[to])
            pairs.emplace_back(from, to);
    };
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        if (culled[p])
            continue;
        for (uint32_t i = index.passBegin[p]; i < index.passBegin[p + 1]; ++i) {
            const AccessRecord& a = index.accesses[i];
            if ((a.flags & kAccessNeedsContent) && next[a.slot] != nextAny[a.slot])
                add(p, next[a.slot]);
            if ((a.flags & kAccessWrite) && next[a.slot + 1] != nextAny[a.slot + 1])
                add(p, next[a.slot + 1]);
        }
    }
    buildRows(desc.passes.size(), pairs, ws, ws.orderEdges);
}

} // namespace glint::graph::detail
