#pragma once
// Text forms of a compiled graph: Graphviz DOT (for people), JSON (for tools) and a
// compact plan text (for golden tests of barrier plans).
#include "graph/compiled_graph.h"
#include "graph/graph_desc.h"

#include <string>

namespace glint::graph {

std::string exportDot(const GraphDesc& desc, const CompiledGraph& graph);
std::string exportJson(const GraphDesc& desc, const CompiledGraph& graph);
// One line per pass and barrier, in execution order: stable, diff-friendly.
std::string planText(const GraphDesc& desc, const CompiledGraph& graph);

// Writes text to a file; throws glint::Error naming the file on failure.
void writeTextFile(const std::string& path, const std::string& text);

} // namespace glint::graph
