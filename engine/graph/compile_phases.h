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

// Whether the access needs the content of the version it names.
bool needsContent(const AccessDecl& access);

GraphIndex validate(const GraphDesc& desc);
std::vector<bool> cull(const GraphDesc& desc, const GraphIndex& index);
std::vector<PassId> order(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled);
void planLifetimes(const GraphDesc& desc, const GraphIndex& index, CompiledGraph& graph);
void planBarriers(const GraphDesc& desc, const GraphIndex& index, CompiledGraph& graph);
void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                CompiledGraph& graph);

std::string passLabel(const GraphDesc& desc, PassId pass);
std::string resourceLabel(const GraphDesc& desc, ResourceId resource);

} // namespace glint::graph::detail
