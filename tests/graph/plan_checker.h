#pragma once
// An independent checker of compiled graph plans (issue #17). It shares no code with the
// compiler: from the declaration alone it derives which write each read must see (per
// mip, by versions), then simulates the compiled frame per subresource through the
// emitted barriers, attachment ops and the memory plan, as the Vulkan spec and the
// synchronization validation layer see it. Its stage/access/layout table is its own.
#include "graph/compiled_graph.h"
#include "graph/graph_desc.h"

#include <string>
#include <vector>

namespace glint::testing {

// Every problem found, one line each ("pass 'x' reads ..."); empty: the plan is right.
std::vector<std::string> checkPlan(const graph::GraphDesc& desc, const graph::CompiledGraph& plan);

} // namespace glint::testing
