#pragma once
// Copies a graph texture (every mip) into an imported image so a test can read it after
// the frame: a transfer pass the graph places barriers around.
#include "gpu/context.h"
#include "gpu/image.h"
#include "gpu/readback.h"
#include "graph/render_graph.h"

#include <memory>
#include <string>

namespace glint::testing {

struct Capture {
    std::unique_ptr<gpu::Image> image;
    uint32_t mips = 1;

    void add(gpu::Context& ctx, graph::RenderGraph& graph, graph::TextureHandle source, VkFormat format,
             const std::string& name, uint32_t mipCount = 1);
    gpu::HostImage read(gpu::Context& ctx, uint32_t mip = 0) const;
};

} // namespace glint::testing
