#pragma once
// Dear ImGui drawn by the render graph: one graphics pass that loads the target's
// content (the frame already blitted there) and draws the panel on top. The font atlas
// is uploaded once by a graph of its own (a transfer pass), then imported each frame in
// the read-only layout it was left in; vertices and indices live in one host-visible
// buffer pair per frame-in-flight slot, written before the slot's frame is recorded.
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "graph/executor.h"
#include "graph/render_graph.h"
#include "imgui_pipeline.h"

#include <memory>
#include <vector>

struct ImDrawData;

namespace glint::view {

class ImGuiPass {
public:
    // Needs a current ImGui context with its fonts added. Uploads the atlas through `executor`
    // (execute(): call before any frame is recorded).
    ImGuiPass(gpu::Context& context, graph::GraphExecutor& executor, VkFormat targetFormat,
              uint32_t framesInFlight);
    ~ImGuiPass();

    // Draws `data` onto `target` in frame slot `slot` (whose previous frame has completed).
    // Returns the target's new version; unchanged when there is nothing to draw.
    graph::TextureHandle addTo(graph::RenderGraph& graph, graph::TextureHandle target, const ImDrawData& data,
                               uint32_t slot);

private:
    struct SlotBuffers {
        std::unique_ptr<gpu::Buffer> vertices;
        std::unique_ptr<gpu::Buffer> indices;
    };
    void uploadFont(graph::GraphExecutor& executor);
    gpu::Buffer& ensure(std::unique_ptr<gpu::Buffer>& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage);

    gpu::Context& context_;
    gpu::GraphicsPipeline pipeline_;
    std::unique_ptr<gpu::Image> font_;
    std::vector<SlotBuffers> slots_;
};

} // namespace glint::view
