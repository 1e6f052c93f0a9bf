#pragma once
// Internal interface between the compiler's phases (see compiler.h for the order). Each
// phase reads the declarations and the Workspace the earlier phases filled, and writes
// its part of the CompiledGraph in place.
#include "graph/compiler.h"
#include "graph/detail/access_info.h"
#include "graph/detail/compile_workspace.h"

#include <vector>

namespace glint::graph::detail {

// Dependency edges between passes into `edges` (from validate()'s access records):
// producer -> user, and reader -> next writer (WAR), leaving out culled passes. `ws` is
// scratch only.
void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled,
                     Workspace& ws, EdgeLists& edges);
// The same with nothing culled (validate()'s build when !index.forward).
void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, Workspace& ws, EdgeLists& edges);

// Whether the access needs the content of the version it names (for the mips it names).
// Inline: every phase asks it for every access.
inline bool needsContent(const AccessDecl& a) {
    if (!isWrite(a.access))
        return true;
    // A write to a later version keeps what earlier passes wrote (attachment loads, writes
    // to single mips); the compiler treats that content as read.
    if (a.access == Access::StorageWrite || a.access == Access::TransferDst)
        return a.version > 0;
    if (isAttachment(a.access))
        return a.version > 0 && !a.clear;
    return true; // read-write
}
// Whether a missing content is an error for the access (a true read), rather than
// "keep whatever is there" (a write that preserves what it does not overwrite).
inline bool readsContent(const AccessDecl& a) {
    return !isWrite(a.access) || a.access == Access::StorageReadWrite;
}
// One past the last mip the access names, for a resource of `mips` levels.
inline uint32_t mipEnd(const AccessDecl& a, uint32_t mips) {
    return a.range.mipCount == kAllMips ? mips : a.range.baseMip + a.range.mipCount;
}

void validate(const GraphDesc& desc, Workspace& ws);
// Per resource: extents, mips, facts, formats, allowed accesses; throws for a bad
// resource declaration (compile_resources.cpp).
void indexResources(const GraphDesc& desc, Workspace& ws);
// Unique pass names (a hash table; saved for the next compile's comparison, which
// validate()'s access walk makes), then unique history names and imports' content states
// (compile_declarations.cpp).
void checkPassNames(const GraphDesc& desc, Workspace& ws);
// Throws for a cycle of dependencies, naming its passes (compile_cycles.cpp).
void checkCycles(const GraphDesc& desc, Workspace& ws);
void checkHistoriesAndImports(const GraphDesc& desc, Workspace& ws);
// Per-mip content of every version from the producers and ws.overwritten, and whether
// every access finds the content it needs; false: some check failed (compile_content.cpp).
bool trackContent(const GraphDesc& desc, Workspace& ws);
// The first error of a graph that validate()'s fast checks rejected, thrown with the message
// and in the order of the checks as written in compile_validate_errors.cpp.
[[noreturn]] void reportFirstError(const GraphDesc& desc, const Workspace& ws);
void cull(const GraphDesc& desc, Workspace& ws, std::vector<bool>& culled);
// The surviving passes in execution order, into ws.executionOrder; graph.passes gets one
// entry per survivor (reused in place), which planBarriers fills.
void order(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled, CompiledGraph& graph);
// order()'s edges between surviving passes when !index.forward: validate()'s edges
// filtered, plus the write-after-read / write-after-write edges past culled writers.
void survivorEdges(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled);
// Edge count of a dependency graph (tests bound the compiler's work with it).
std::size_t edgeCount(const EdgeLists& edges);
// cull()'s walk of a forward graph, from the last pass back, with planLifetimes' walk of the
// accesses fused in (compile_lifetimes.cpp): `kept` as in cull(), one byte per pass at
// kept[1 + p]; sets ws.lifetimesTraced.
void traceForward(const GraphDesc& desc, Workspace& ws, uint8_t* kept);
void planLifetimes(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);
// The memory plan; leaves the alias waits (ws.waits, ws.aliasState, ws.aliasedBuffers) for
// planBarriers, which runs after it.
void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                Workspace& ws, CompiledGraph& graph);
void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);

std::string passLabel(const GraphDesc& desc, PassId pass);
std::string resourceLabel(const GraphDesc& desc, ResourceId resource);

} // namespace glint::graph::detail
