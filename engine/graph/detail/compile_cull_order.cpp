// Phases 2 and 3: cull passes whose results nobody needs, then order the rest.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <functional>

namespace glint::graph::detail {

void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled,
                     Workspace& ws, std::vector<std::vector<PassId>>& edges) {
    resetRows(edges, desc.passes.size());
    auto add = [&](PassId from, PassId to) {
        if (from != kInvalidId && to != kInvalidId && from != to && !culled[from] && !culled[to])
            edges[from].push_back(to); // duplicates removed at the end: no scan per edge
    };
    std::vector<PassId>& nextWriter = ws.nextWriter; // per version: the first surviving writer of it or later
    for (const auto& versions : index.versions) {
        // A reader of any version must run before the next writer that survives culling:
        // with a culled writer in between, the edge goes past it (write after read).
        nextWriter.assign(versions.size() + 1, kInvalidId);
        for (std::size_t v = versions.size(); v-- > 0;) {
            nextWriter[v] = nextWriter[v + 1];
            for (PassId w : versions[v].overwriters)
                if (!culled[w])
                    nextWriter[v] = w;
        }
        for (std::size_t v = 0; v < versions.size(); ++v) {
            const VersionUse& use = versions[v];
            for (PassId reader : use.readers) {
                add(use.producer, reader);
                add(reader, nextWriter[v]);
            }
            for (PassId writer : use.overwriters) {
                add(use.producer, writer);      // write after write
                add(writer, nextWriter[v + 1]); // ... through culled writers too
            }
        }
    }
    // Read after write, per mip: a reader waits for the producer of each mip it reads, which
    // may be older than its version's producer (single-mip writes in between).
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (!needsContent(a))
                continue;
            const VersionUse& use = index.versions[a.resource][a.version];
            PassId last = kInvalidId;
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, index.mips[a.resource]); ++m)
                if (use.content[m] != last)
                    add(last = use.content[m], p);
        }
    for (auto& out : edges) {
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }
}

std::size_t edgeCount(const std::vector<std::vector<PassId>>& edges) {
    std::size_t n = 0;
    for (const auto& out : edges)
        n += out.size();
    return n;
}

void cull(const GraphDesc& desc, Workspace& ws, std::vector<bool>& culled) {
    const GraphIndex& index = ws.index;
    std::vector<uint8_t>& kept = ws.kept;
    kept.assign(desc.passes.size(), 0);
    std::vector<PassId>& work = ws.work;
    work.clear();
    auto keep = [&](PassId p) {
        if (p != kInvalidId && !kept[p]) {
            kept[p] = 1;
            work.push_back(p);
        }
    };
    // Roots: declared side effects, writes that leave the graph (imports, history for the
    // next frame) and the producers of declared outputs.
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        bool root = desc.passes[p].sideEffect;
        for (const AccessDecl& a : desc.passes[p].accesses) {
            const ResourceFacts& r = ws.facts[a.resource];
            if (isWrite(a.access) && (r.imported || r.hasHistory))
                root = true;
        }
        if (root)
            keep(p);
    }
    // An output needs the content of every mip of its last version, whoever wrote it.
    for (const OutputDecl& o : desc.outputs) {
        const auto& versions = index.versions[o.resource];
        if (!versions.empty())
            for (PassId producer : versions.back().content)
                keep(producer);
    }
    // Everything a kept pass needs stays. Lifetimes later extend over every kept pass that
    // touches a resource, so the inputs of a side-effect-only pass stay alive until it runs.
    while (!work.empty()) {
        const PassId p = work.back();
        work.pop_back();
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (!needsContent(a))
                continue;
            const VersionUse& use = index.versions[a.resource][a.version];
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, index.mips[a.resource]); ++m)
                keep(use.content[m]); // per mip: a clear of another mip does not hide its producer
        }
    }
    culled.resize(desc.passes.size());
    for (PassId p = 0; p < desc.passes.size(); ++p)
        culled[p] = !kept[p];
}

void order(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled, CompiledGraph& graph) {
    // Edges again, now that culling is known: a reader's write-after-read edge goes to the
    // next *surviving* writer. validate()'s edges (nothing culled) reach the same passes
    // through chains, so a graph without cycles there has none here.
    dependencyEdges(desc, ws.index, culled, ws, ws.orderEdges);
    const auto& edges = ws.orderEdges;
    std::vector<uint32_t>& indegree = ws.indegree;
    indegree.assign(desc.passes.size(), 0);
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p])
            for (PassId to : edges[p])
                ++indegree[to];
    // Kahn's algorithm; among ready passes the earliest declared goes first, so the same
    // declarations always give the same order, and it follows the author's intent. The
    // ready set is a min-heap in reused storage.
    std::vector<PassId>& ready = ws.ready;
    ready.clear();
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p] && indegree[p] == 0)
            ready.push_back(p); // ascending: already a min-heap
    std::size_t count = 0;
    while (!ready.empty()) {
        std::pop_heap(ready.begin(), ready.end(), std::greater<>{});
        const PassId p = ready.back();
        ready.pop_back();
        if (count == graph.passes.size())
            graph.passes.emplace_back();
        PassPlan& plan = graph.passes[count++];
        plan.pass = p;
        plan.barriers.images.clear();
        plan.barriers.buffers.clear();
        plan.attachments.clear();
        plan.renderExtent = {};
        for (PassId to : edges[p])
            if (!culled[to] && --indegree[to] == 0) {
                ready.push_back(to);
                std::push_heap(ready.begin(), ready.end(), std::greater<>{});
            }
    }
    graph.passes.resize(count);
}

} // namespace glint::graph::detail
