#pragma once
// SSR tile classification (issue #12 item 3): a compute pass that lists the tiles (the
// trace's workgroup footprint) holding a pixel to trace, with the indirect dispatch
// arguments for them, and writes the output of every other tile itself. The trace then
// runs one workgroup per listed tile (vkCmdDispatchIndirect): pixels that do not trace
// cost nothing there, and the image is the same as a full-screen trace's.
#include "gpu/pipeline.h"
#include "graph/render_graph.h"

#include <map>
#include <memory>

namespace glint::passes {

struct SsrTileList {
    graph::BufferHandle arguments; // VkDispatchIndirectCommand, read as INDIRECT_COMMAND_READ
    graph::BufferHandle tiles;     // uint per listed tile: x | y << 16
};

class SsrTileClassifier {
public:
    struct Inputs {
        graph::TextureHandle normalMask; // what decides whether a pixel traces
        graph::TextureHandle reflection; // written for the tiles not listed
        graph::TextureHandle hits;       // likewise, instrumented runs only (else invalid)
        graph::Extent size;              // of the traced images (half the screen at half resolution)
        bool halfResolution = false;     // a texel is a 2x2 quad, tracing if any of its pixels does
        uint32_t tileWidth = 8, tileHeight = 16;
        float maxRoughness = 1.0f;
    };
    struct Outputs {
        SsrTileList tiles;
        graph::TextureHandle reflection; // the versions of Inputs::reflection / hits the classification wrote
        graph::TextureHandle hits;
    };

    explicit SsrTileClassifier(gpu::Context& context) : context_(context) {}

    // Adds the argument reset and classification passes.
    Outputs addTo(graph::RenderGraph& graph, const Inputs& in) const;

private:
    const gpu::ComputePipeline& pipeline(uint32_t tileWidth, uint32_t tileHeight, bool instrumented,
                                         bool half) const;
    gpu::Context& context_;
    // Made on first use; addTo stays const for its callers (one thread builds a graph at a time).
    mutable std::map<uint64_t, std::unique_ptr<gpu::ComputePipeline>> pipelines_;
};

} // namespace glint::passes
