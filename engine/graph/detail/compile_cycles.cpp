// Phase 1, last check: cycles. Versioned handles do not prevent them: a pass that reads an
// old version of one resource while its producer reads what that pass writes closes a loop.
// Only a graph with an edge to an earlier-declared pass can have one, so validate() runs
// this only when GraphIndex::forward is false.
#include "graph/detail/compile_phases.h"

#include <algorithm>

namespace glint::graph::detail {
namespace {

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

} // namespace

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
        throw GraphError("render graph: cycle detected: " + describeCycle(desc, edges, ws.remaining));
}

} // namespace glint::graph::detail
