#pragma once
// Passes several GPU tests build their graphs from, over the test-only shaders
// (tests/shaders): a predictable pattern, an inversion, and a copy out of the graph.
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "graph/render_graph.h"

#include <cstdint>

namespace glint::testing {

struct TestPipelines {
    explicit TestPipelines(gpu::Context& context);
    gpu::ComputePipeline pattern; // test_pattern.comp
    gpu::ComputePipeline invert;  // test_invert.comp
};

// Fills `target` (RGBA8) with test_pattern.comp: texel (x, y) is
// ((x * 7 + seed) & 255, (y * 13) & 255, (x ^ y) & 255, 255). Returns its new version.
graph::TextureHandle addPatternPass(graph::RenderGraph& graph, const gpu::ComputePipeline& pattern,
                                    graph::TextureHandle target, uint32_t seed, const char* name = "pattern");
// target = 1 - source (rgb), by test_invert.comp. Returns target's new version.
graph::TextureHandle addInvertPass(graph::RenderGraph& graph, const gpu::ComputePipeline& invert,
                                   graph::TextureHandle source, graph::TextureHandle target,
                                   const char* name);
// A transfer pass copying mip 0 of `source` into `target` (typically imported for a
// readback). Returns target's new version.
graph::TextureHandle addCopyOut(graph::RenderGraph& graph, graph::TextureHandle source,
                                graph::TextureHandle target, const char* name = "export");

// Texels of `image` that differ from addPatternPass's pattern.
std::size_t wrongPatternTexels(const gpu::HostImage& image, uint32_t seed = 5);

} // namespace glint::testing
