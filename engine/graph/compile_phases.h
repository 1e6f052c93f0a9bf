#pragma once
// Internal interface between the compiler's phases (see compiler.h for the order).
#include "graph/compiler.h"

#include <vector>

namespace glint::graph::detail {

// Who produces, reads and overwrites each version of each resource.
struct VersionUse {
    PassId producer = kInvalidId;
    std::vector<PassId> readers;     // passes that need this version's content
    std::vector<PassId> overwriters; // passes that write it, making the next version
    // Per mip (one entry for a buffer): the pass whose write this version holds there;
    // kInvalidId: the resource's initial content. A write covers only the mips it names,
    // so the other mips keep an older producer (a clear of mip 1 keeps mip 0's writer).
    std::vector<PassId> content;
    std::vector<uint8_t> overwritten; // per mip: whether the write of this version covers it
};

struct GraphIndex {
    std::vector<std::vector<VersionUse>> versions; // [resource][version]
    std::vector<std::vector<PassId>> edges;        // dependencyEdges() of all passes
    std::vector<Extent> extents;                   // per texture, as created
    std::vector<uint32_t> mips;                    // per texture, as created
};

// Dependency edges between passes: producer -> user, and reader -> next writer (WAR).
std::vector<std::vector<PassId>> dependencyEdges(const GraphDesc& desc, const GraphIndex& index,
                                                 const std::vector<bool>& culled);

// Whether the access needs the content of the version it names (for the mips it names).
bool needsContent(const AccessDecl& access);
// Whether a missing content is an error for the access (a true read), rather than
// "keep whatever is there" (a write that preserves what it does not overwrite).
bool readsContent(const AccessDecl& access);
// One past the last mip the access names, for a resource of `mips` levels.
uint32_t mipEnd(const AccessDecl& access, uint32_t mips);

GraphIndex validate(const GraphDesc& desc);
void checkDeclarations(const GraphDesc& desc);               // compile_declarations.cpp
void trackContent(const GraphDesc& desc, GraphIndex& index); // compile_content.cpp
bool hasInitialContent(const ResourceDecl& resource);
std::vector<bool> cull(const GraphDesc& desc, const GraphIndex& index);
std::vector<PassId> order(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled);
// Edge count of a dependency graph (tests bound the compiler's work with it).
std::size_t edgeCount(const std::vector<std::vector<PassId>>& edges);
void planLifetimes(const GraphDesc& desc, const GraphIndex& index, CompiledGraph& graph);
void planBarriers(const GraphDesc& desc, const GraphIndex& index, CompiledGraph& graph);
void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                CompiledGraph& graph);

std::string passLabel(const GraphDesc& desc, PassId pass);
std::string resourceLabel(const GraphDesc& desc, ResourceId resource);

} // namespace glint::graph::detail
