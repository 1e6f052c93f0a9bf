#pragma once
// The passes that bring a frame to the window: the composite's sRGB image blitted into
// the imported swapchain image, and (for screenshots) the swapchain image copied into a
// host-visible buffer. Both are ordinary transfer passes: the graph places the barriers.
#include "gpu/buffer.h"
#include "graph/render_graph.h"
#include "io/png.h"

#include <vulkan/vulkan.h>

namespace glint::view {

// Blits `source` (same size) into `swapchain`, converting RGBA/BGRA; returns its new version.
graph::TextureHandle addPresentBlit(graph::RenderGraph& graph, graph::TextureHandle source,
                                    graph::TextureHandle swapchain);

// Copies `image` (width * height texels of 4 bytes) into `readback`.
graph::BufferHandle addScreenshotCopy(graph::RenderGraph& graph, graph::TextureHandle image,
                                      graph::BufferHandle readback);

// The copied texels as an RGBA8 image: BGRA swapchain formats are swizzled back.
io::Rgba8Image screenshotImage(const gpu::Buffer& readback, VkFormat format, VkExtent2D extent);

} // namespace glint::view
