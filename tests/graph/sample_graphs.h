#pragma once
// The samples' frame graphs, declared as passes/common/scene_frame.cpp and the pass
// classes declare them (those need a GPU to build their pipelines; the declarations
// alone do not). Keep in step with passes/*/ *_pass.cpp.
#include "graph/render_graph.h"

namespace glint::testing {

struct SampleFrameOptions {
    bool deferred = true;
    bool ssr = true;
    bool hiz = true;
    bool instrumented = false; // statistics buffer, hit texture, readback
    bool hitMaskView = false;  // --view hitmask: the debug view replaces the SSR color
};

// As plain data: two of its buffers are imports of host-visible buffers.
graph::GraphDesc sampleFrame(const SampleFrameOptions& options, graph::Extent extent = {64, 36});

} // namespace glint::testing
