// Phases 2 and 3: cull passes whose results nobody needs, then order the rest.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <functional>

namespace glint::graph::detail {

namespace {

// `kept` holds one byte per pass at kept[1 + p] and a spare byte at kept[0], so that
// kept[producer + 1] is a valid entry for every producer: kInvalidId (the resource's
// initial content, no pass) wraps around to the spare byte. The walks below then need no
// test for it.
inline uint8_t& keptEntry(uint8_t* kept, PassId p) {
    return kept[static_cast<uint32_t>(p + 1u)];
}

// Marks pass p kept; `added` hears of each newly kept pass (a worklist).
template <class Added> inline void keep(PassId p, uint8_t* kept, Added&& added) {
    if (p != kInvalidId && !keptEntry(kept, p)) {
        keptEntry(kept, p) = 1;
        added(p);
    }
}

// An output needs the content of every mip of its last version, whoever wrote it.
template <class Added>
void keepOutputProducers(const GraphDesc& desc, const GraphIndex& index, uint8_t* kept, Added&& added) {
    for (const OutputDecl& o : desc.outputs)
        if (const uint32_t end = index.versionBase[o.resource + 1]; end > index.versionBase[o.resource])
            for (uint32_t m = 0; m < index.mips[o.resource]; ++m)
                keep(index.content[index.contentBegin[end - 1] + m], kept, added);
}

// Everything a kept pass needs stays. Lifetimes later extend over every kept pass that
// touches a resource, so the inputs of a side-effect-only pass stay alive until it runs.
// Raw pointers: the uint8_t stores to `kept` could alias the index's vectors otherwise.
struct ContentView {
    const AccessRecord* records;
    const uint32_t* passBegin;
    const uint32_t* contentBegin;
    const PassId* content;
};

template <class Added> inline void keepInputs(const ContentView& v, PassId p, uint8_t* kept, Added&& added) {
    for (const AccessRecord *a = v.records + v.passBegin[p], *end = v.records + v.passBegin[p + 1]; a != end;
         ++a) {
        if (!(a->flags & kAccessNeedsContent))
            continue;
        const PassId* mipContent = v.content + v.contentBegin[a->slot];
        for (uint32_t m = a->mipBegin; m < a->mipEnd; ++m)
            keep(mipContent[m], kept, added); // per mip: a clear of another mip does not hide its producer
    }
}

} // namespace

void cull(const GraphDesc& desc, Workspace& ws, std::vector<bool>& culled) {
    const GraphIndex& index = ws.index;
    const std::size_t passCount = desc.passes.size();
    // Roots (validate() found them): declared side effects, writes that leave the graph
    // (imports, history for the next frame).
    std::vector<uint8_t>& kept = ws.kept;
    kept.resize(passCount + 1);
    kept[0] = 0;
    std::copy(index.passRoot.begin(), index.passRoot.end(), kept.begin() + 1);
    uint8_t* const keptPass = kept.data();
    const ContentView view{index.accesses.data(), index.passBegin.data(), index.contentBegin.data(),
                           index.content.data()};
    std::vector<PassId>& work = ws.work;
    work.clear();
    if (index.forward) {
        // Every producer a pass reads was declared before it (GraphIndex::forward), so one
        // walk from the last pass back reaches them all, without a worklist.
        // planLifetimes' walk of the accesses comes along (traceForward).
        keepOutputProducers(desc, index, keptPass, [](PassId) {});
        traceForward(desc, ws, keptPass);
    } else {
        ws.lifetimesTraced = false;
        auto push = [&](PassId p) { work.push_back(p); };
        for (PassId p = 0; p < passCount; ++p)
            if (keptEntry(keptPass, p))
                work.push_back(p);
        keepOutputProducers(desc, index, keptPass, push);
        while (!work.empty()) {
            const PassId p = work.back();
            work.pop_back();
            keepInputs(view, p, keptPass, push);
        }
    }
    culled.resize(passCount);
    // The same loop numbers a forward graph's kept passes in declaration order, which is
    // their execution order (order()): planLifetimes and order() read it (Workspace::execIndex).
    ws.execIndex.resize(passCount + 1);
    uint32_t* const execIndex = ws.execIndex.data() + 1;
    execIndex[-1] = kInvalidId;
    uint32_t keptCount = 0;
    for (PassId p = 0; p < passCount; ++p) {
        const uint32_t keep = keptEntry(keptPass, p);
        culled[p] = !keep;
        execIndex[p] = keptCount | (keep - 1); // kInvalidId when culled, without a branch
        keptCount += keep;
    }
    ws.keptCount = keptCount;
}

void order(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled, CompiledGraph& graph) {
    ws.orderEdges.clear();
    if (ws.index.forward) {
        // Every edge goes to a later-declared pass, and so does every edge between survivors
        // (each stands for a chain of such edges): Kahn's algorithm below, which runs the
        // earliest declared ready pass first, would take them in declaration order.
        // Without a branch on whether cull() kept the pass (and without the vector<bool>): a
        // culled pass writes the spare entry past the kept ones, which goes again at the end.
        const uint32_t kept = ws.keptCount;
        ws.executionOrder.resize(std::size_t(kept) + 1);
        PassId* const ids = ws.executionOrder.data();
        const uint32_t* const execIndex = ws.execIndex.data() + 1;
        for (PassId p = 0; p < desc.passes.size(); ++p)
            ids[std::min(execIndex[p], kept)] = p; // kInvalidId (culled): the spare ids[kept]
        ws.executionOrder.resize(kept);
        graph.passes.resize(kept);
        return;
    }
    // The edges now that culling is known: a reader's write-after-read edge goes to the
    // next *surviving* writer. validate()'s edges (nothing culled) reach the same passes
    // through chains, so a graph without cycles there has none here.
    survivorEdges(desc, ws, culled);
    const EdgeLists& edges = ws.orderEdges;
    std::vector<uint32_t>& indegree = ws.indegree;
    indegree.assign(desc.passes.size(), 0);
    for (const PassId to : edges.to)
        ++indegree[to];
    // Kahn's algorithm; among ready passes the earliest declared goes first, so the same
    // declarations always give the same order, and it follows the author's intent. The
    // ready set is a min-heap in reused storage.
    std::vector<PassId>& ready = ws.ready;
    ready.clear();
    std::vector<PassId>& executed = ws.executionOrder;
    executed.clear();
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p] && indegree[p] == 0)
            ready.push_back(p); // ascending: already a min-heap
    while (!ready.empty()) {
        std::pop_heap(ready.begin(), ready.end(), std::greater<>{});
        const PassId p = ready.back();
        ready.pop_back();
        executed.push_back(p);
        for (const PassId* to = edges.rowBegin(p); to != edges.rowEnd(p); ++to)
            if (--indegree[*to] == 0) {
                ready.push_back(*to);
                std::push_heap(ready.begin(), ready.end(), std::greater<>{});
            }
    }
    graph.passes.resize(executed.size());
}

} // namespace glint::graph::detail
