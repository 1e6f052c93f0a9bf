#pragma once
// Internal interface between the compiler's phases (see compiler.h for the order). Each
// phase reads the declarations and the Workspace the earlier phases filled, and writes
// its part of the CompiledGraph in place.
#include "graph/compile_workspace.h"
#include "graph/compiler.h"

#include <vector>

namespace glint::graph::detail {

// Dependency edges between passes into `edges`: producer -> user, and reader -> next
// writer (WAR), leaving out culled passes.
void dependencyEdges(const GraphDesc& desc, const GraphIndex& index, const std::vector<bool>& culled,
                     Workspace& ws, std::vector<std::vector<PassId>>& edges);

// Whether the access needs the content of the version it names (for the mips it names).
bool needsContent(const AccessDecl& access);
// Whether a missing content is an error for the access (a true read), rather than
// "keep whatever is there" (a write that preserves what it does not overwrite).
bool readsContent(const AccessDecl& access);
// One past the last mip the access names, for a resource of `mips` levels.
uint32_t mipEnd(const AccessDecl& access, uint32_t mips);

void validate(const GraphDesc& desc, Workspace& ws);
// A fresh workspace's validate (tests read the index).
GraphIndex validate(const GraphDesc& desc);
void checkDeclarations(const GraphDesc& desc, Workspace& ws); // compile_declarations.cpp
void trackContent(const GraphDesc& desc, GraphIndex& index);  // compile_content.cpp
bool hasInitialContent(const ResourceDecl& resource);
void cull(const GraphDesc& desc, Workspace& ws, std::vector<bool>& culled);
// The surviving passes in execution order, into graph.passes (reused in place).
void order(const GraphDesc& desc, Workspace& ws, const std::vector<bool>& culled, CompiledGraph& graph);
// Edge count of a dependency graph (tests bound the compiler's work with it).
std::size_t edgeCount(const std::vector<std::vector<PassId>>& edges);
void planLifetimes(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);
void planBarriers(const GraphDesc& desc, Workspace& ws, CompiledGraph& graph);
void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                Workspace& ws, CompiledGraph& graph);

std::string passLabel(const GraphDesc& desc, PassId pass);
std::string resourceLabel(const GraphDesc& desc, ResourceId resource);

} // namespace glint::graph::detail
