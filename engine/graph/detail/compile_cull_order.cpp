// Phases 2 and 3: cull passes whose results nobody needs, then order the rest.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <functional>

namespace glint::graph::detail {

namespace {

// kAnyCulled false: validate()'s build, where nothing is culled yet; the culled tests drop
// out at compile time (a std::vector<bool> bit read per endpoint of every edge otherwise).
template <bool kAnyCulled>
void buildEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>* culledPasses,
                Workspace& ws, std::vector<std::vector<PassId>>& edges) {
    resetRows(edges, desc.passes.size());
    auto culled = [&](PassId p) {
        if constexpr (kAnyCulled)
            return bool((*culledPasses)[p]);
        else
            return false;
    };
    auto add = [&](PassId from, PassId to) {
        if (from != kInvalidId && to != kInvalidId && from != to && !culled(from) && !culled(to))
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
                if (!culled(w))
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
            // The version's producer -> p edge came with its readers above: a mip that
            // holds the producer's write adds nothing (and would only be sorted away).
            PassId last = kInvalidId;
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, index.mips[a.resource]); ++m)
                if (const PassId writer = use.content[m]; writer != last) {
                    last = writer;
                    if (writer != use.producer)
                        add(writer, p);
                }
        }
    for (auto& out : edges) {
        if (out.size() <= 16) // most passes have a few edges: no introsort call for them
            for (std::size_t i = 1; i < out.size(); ++i)
                for (std::size_t j = i; j > 0 && out[j - 1] > out[j]; --j)
                    std::swap(out[j - 1], out[j]);
        else
            std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }
}

} // namespace

void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled,
                     Workspace& ws, std::vector<std::vector<PassId>>& edges) {
    buildEdges<true>(desc, index, &culled, ws, edges);
}

void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, Workspace& ws,
                     std::vector<std::vector<PassId>>& edges) {
    buildEdges<false>(desc, index, nullptr, ws, edges);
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

namespace {

// The edges between surviving passes, from validate()'s edges (built with nothing culled)
// instead of a second build. They differ only where a culled pass overwrote a version:
// validate()'s write-after-read and write-after-write edges then end at that culled
// writer, and here they go on to the next surviving writer. Every other edge between two
// survivors is the same in both, so filtering validate()'s lists and adding those few gives
// exactly what dependencyEdges(culled) would, in the same sorted order.
void survivorEdges(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled) {
    const auto& full = ws.index.edges;
    auto& edges = ws.orderEdges;
    resetRows(edges, desc.passes.size());
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (!culled[p])
            for (PassId to : full[p])
                if (!culled[to])
                    edges[p].push_back(to);
    std::vector<uint8_t>& touched = ws.kept; // rows that gained an edge (cull is done with it)
    touched.assign(desc.passes.size(), 0);
    bool anyTouched = false;
    auto add = [&](PassId from, PassId to) {
        if (from != kInvalidId && to != kInvalidId && from != to && !culled[from] && !culled[to]) {
            edges[from].push_back(to);
            touched[from] = 1;
            anyTouched = true;
        }
    };
    std::vector<PassId>& nextWriter = ws.nextWriter; // per version, as in dependencyEdges()
    std::vector<PassId>& nextAnyWriter = ws.work;    // the same with nothing culled
    for (const auto& versions : ws.index.versions) {
        bool culledWriter = false;
        for (const VersionUse& use : versions)
            for (PassId w : use.overwriters)
                culledWriter = culledWriter || culled[w];
        if (!culledWriter)
            continue;
        nextWriter.assign(versions.size() + 1, kInvalidId);
        nextAnyWriter.assign(versions.size() + 1, kInvalidId);
        for (std::size_t v = versions.size(); v-- > 0;) {
            nextWriter[v] = nextWriter[v + 1];
            nextAnyWriter[v] = nextAnyWriter[v + 1];
            for (PassId w : versions[v].overwriters) {
                nextAnyWriter[v] = w;
                if (!culled[w])
                    nextWriter[v] = w;
            }
        }
        for (std::size_t v = 0; v < versions.size(); ++v) {
            const VersionUse& use = versions[v];
            if (nextWriter[v] != nextAnyWriter[v])
                for (PassId reader : use.readers)
                    add(reader, nextWriter[v]);
            if (nextWriter[v + 1] != nextAnyWriter[v + 1])
                for (PassId writer : use.overwriters)
                    add(writer, nextWriter[v + 1]);
        }
    }
    if (anyTouched)
        for (PassId p = 0; p < desc.passes.size(); ++p)
            if (touched[p]) {
                std::sort(edges[p].begin(), edges[p].end());
                edges[p].erase(std::unique(edges[p].begin(), edges[p].end()), edges[p].end());
            }
}

} // namespace

void order(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled, CompiledGraph& graph) {
    // The edges now that culling is known: a reader's write-after-read edge goes to the
    // next *surviving* writer. validate()'s edges (nothing culled) reach the same passes
    // through chains, so a graph without cycles there has none here.
    survivorEdges(desc, ws, culled);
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
