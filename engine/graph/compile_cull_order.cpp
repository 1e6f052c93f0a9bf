// Phases 2 and 3: cull passes whose results nobody needs, then order the rest.
#include "graph/access_info.h"
#include "graph/compile_phases.h"

#include <algorithm>
#include <functional>
#include <queue>

namespace glint::graph::detail {

std::vector<std::vector<PassId>> dependencyEdges(const GraphDesc& desc, const GraphIndex& index,
                                                 const std::vector<bool>& culled) {
    std::vector<std::vector<PassId>> edges(desc.passes.size());
    auto add = [&](PassId from, PassId to) {
        if (from == kInvalidId || from == to || culled[from] || culled[to])
            return;
        if (std::find(edges[from].begin(), edges[from].end(), to) == edges[from].end())
            edges[from].push_back(to);
    };
    for (const auto& versions : index.versions)
        for (const VersionUse& v : versions) {
            for (PassId reader : v.readers)
                add(v.producer, reader);
            for (PassId writer : v.overwriters) {
                add(v.producer, writer); // write after write
                for (PassId reader : v.readers)
                    add(reader, writer); // write after read
            }
        }
    for (auto& out : edges)
        std::sort(out.begin(), out.end());
    return edges;
}

std::vector<bool> cull(const GraphDesc& desc, const GraphIndex& index) {
    std::vector<bool> kept(desc.passes.size(), false);
    std::vector<PassId> work;
    auto keep = [&](PassId p) {
        if (p != kInvalidId && !kept[p]) {
            kept[p] = true;
            work.push_back(p);
        }
    };
    // Roots: declared side effects, writes that leave the graph (imports, history for the
    // next frame) and the producers of declared outputs.
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        bool root = desc.passes[p].sideEffect;
        for (const AccessDecl& a : desc.passes[p].accesses) {
            const ResourceDecl& r = desc.resources[a.resource];
            if (isWrite(a.access) && (r.imported || r.hasHistory))
                root = true;
        }
        if (root)
            keep(p);
    }
    for (const OutputDecl& o : desc.outputs) {
        const auto& versions = index.versions[o.resource];
        if (!versions.empty())
            keep(versions.back().producer);
    }
    // Everything a kept pass needs stays. Lifetimes later extend over every kept pass that
    // touches a resource, so the inputs of a side-effect-only pass stay alive until it runs.
    while (!work.empty()) {
        const PassId p = work.back();
        work.pop_back();
        for (const AccessDecl& a : desc.passes[p].accesses)
            if (needsContent(a) && a.version < index.versions[a.resource].size())
                keep(index.versions[a.resource][a.version].producer);
    }
    std::vector<bool> culled(desc.passes.size());
    for (PassId p = 0; p < desc.passes.size(); ++p)
        culled[p] = !kept[p];
    return culled;
}

std::vector<PassId> order(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled) {
    const auto& edges = index.edges; // of all passes; culled ones are skipped below
    std::vector<uint32_t> indegree(desc.passes.size(), 0);
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p])
            for (PassId to : edges[p])
                ++indegree[to];
    // Kahn's algorithm; among ready passes the earliest declared goes first, so the same
    // declarations always give the same order, and it follows the author's intent.
    std::priority_queue<PassId, std::vector<PassId>, std::greater<>> ready;
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p] && indegree[p] == 0)
            ready.push(p);
    std::vector<PassId> result;
    while (!ready.empty()) {
        const PassId p = ready.top();
        ready.pop();
        result.push_back(p);
        for (PassId to : edges[p])
            if (!culled[to] && --indegree[to] == 0)
                ready.push(to);
    }
    return result;
}

} // namespace glint::graph::detail
