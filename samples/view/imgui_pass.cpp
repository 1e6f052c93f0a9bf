#include "imgui_pass.h"

#include "gpu/context.h"
#include "graph/pass_context.h"

#include <algorithm>
#include <cstring>
#include <imgui.h>

namespace glint::view {

using namespace graph;

namespace {

// The atlas after its upload: sampled by fragment shaders, in the graph's read layout.
ImportedState fontState(bool uploaded) {
    ImportedState s;
    if (uploaded) {
        s.initialLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
        s.initialStage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
        s.initialAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    } else {
        s.hasContent = false;
    }
    s.finalLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    s.finalAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    return s;
}

// One ImGui draw command, copied out of the draw list (which the next NewFrame reuses).
struct DrawCommand {
    VkRect2D scissor;
    uint32_t indexCount;
    uint32_t firstIndex;
    int32_t vertexOffset;
};

} // namespace

ImGuiPass::ImGuiPass(gpu::Context& context, GraphExecutor& executor, VkFormat targetFormat,
                     uint32_t framesInFlight)
    : context_(context), pipeline_(context, imguiPipelineDesc(targetFormat)), slots_(framesInFlight) {
    uploadFont(executor);
}

ImGuiPass::~ImGuiPass() = default;

void ImGuiPass::uploadFont(GraphExecutor& executor) {
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    const VkDeviceSize bytes = VkDeviceSize(width) * VkDeviceSize(height) * 4;
    gpu::Buffer staging(context_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload);
    staging.upload(pixels, bytes);
    font_ = std::make_unique<gpu::Image>(
        context_, gpu::ImageDesc{"imgui-font", VK_FORMAT_R8G8B8A8_UNORM, uint32_t(width), uint32_t(height), 1,
                                 1, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});

    RenderGraph graph({uint32_t(width), uint32_t(height)});
    auto source = graph.importBuffer("imgui-font-staging", staging, ImportedState::hostWritten());
    auto font = graph.importTexture("imgui-font", *font_, fontState(false));
    graph.addPass(
        "imgui-font-upload", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.read(source, Access::TransferSrc);
            font = b.copyDestination(font);
        },
        [source, font, width, height](PassContext& ctx) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {uint32_t(width), uint32_t(height), 1};
            vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(source), ctx.image(font).handle(),
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    executor.execute(graph);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(font_.get()));
}

gpu::Buffer& ImGuiPass::ensure(std::unique_ptr<gpu::Buffer>& buffer, VkDeviceSize bytes,
                               VkBufferUsageFlags usage) {
    // Grows by half again so a panel that changes a little does not reallocate every frame.
    // Safe to replace: the slot's previous frame, the only user, has completed.
    if (!buffer || buffer->size() < bytes)
        buffer = std::make_unique<gpu::Buffer>(context_, std::max<VkDeviceSize>(bytes + bytes / 2, 4096),
                                               usage, gpu::MemoryUsage::Upload);
    return *buffer;
}

TextureHandle ImGuiPass::addTo(RenderGraph& graph, TextureHandle target, const ImDrawData& data,
                               uint32_t slot) {
    if (data.TotalVtxCount == 0 || data.TotalIdxCount == 0)
        return target;
    SlotBuffers& buffers = slots_[slot];
    gpu::Buffer& vertices = ensure(buffers.vertices, VkDeviceSize(data.TotalVtxCount) * sizeof(ImDrawVert),
                                   VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    gpu::Buffer& indices = ensure(buffers.indices, VkDeviceSize(data.TotalIdxCount) * sizeof(ImDrawIdx),
                                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

    const Extent extent = graph.desc().outputExtent;
    std::vector<DrawCommand> commands;
    auto* vertexOut = static_cast<ImDrawVert*>(vertices.mapped());
    auto* indexOut = static_cast<ImDrawIdx*>(indices.mapped());
    uint32_t vertexBase = 0, indexBase = 0;
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList* list = data.CmdLists[l];
        std::memcpy(vertexOut + vertexBase, list->VtxBuffer.Data, list->VtxBuffer.Size * sizeof(ImDrawVert));
        std::memcpy(indexOut + indexBase, list->IdxBuffer.Data, list->IdxBuffer.Size * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback || cmd.ElemCount == 0)
                continue; // the panel installs no callbacks
            // Clip rectangles are in display coordinates: scale to pixels, clamp to the target.
            const ImVec2 s = data.FramebufferScale;
            const float x0 =
                std::clamp((cmd.ClipRect.x - data.DisplayPos.x) * s.x, 0.0f, float(extent.width));
            const float y0 =
                std::clamp((cmd.ClipRect.y - data.DisplayPos.y) * s.y, 0.0f, float(extent.height));
            const float x1 =
                std::clamp((cmd.ClipRect.z - data.DisplayPos.x) * s.x, 0.0f, float(extent.width));
            const float y1 =
                std::clamp((cmd.ClipRect.w - data.DisplayPos.y) * s.y, 0.0f, float(extent.height));
            if (x1 <= x0 || y1 <= y0)
                continue;
            commands.push_back({{{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}},
                                cmd.ElemCount,
                                indexBase + cmd.IdxOffset,
                                int32_t(vertexBase + cmd.VtxOffset)});
        }
        vertexBase += uint32_t(list->VtxBuffer.Size);
        indexBase += uint32_t(list->IdxBuffer.Size);
    }
    if (commands.empty())
        return target;

    const ImGuiTransform transform{{2.0f / data.DisplaySize.x, 2.0f / data.DisplaySize.y},
                                   {-1.0f - data.DisplayPos.x * 2.0f / data.DisplaySize.x,
                                    -1.0f - data.DisplayPos.y * 2.0f / data.DisplaySize.y}};
    auto vertexHandle = graph.importBuffer("imgui-vertices", vertices, ImportedState::hostWritten());
    auto indexHandle = graph.importBuffer("imgui-indices", indices, ImportedState::hostWritten());
    auto font = graph.importTexture("imgui-font", *font_, fontState(true));
    graph.addPass(
        "imgui", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.read(vertexHandle, Access::VertexRead);
            b.read(indexHandle, Access::IndexRead);
            b.sample(font);
            target = b.colorAttachment(target); // no clear: loads the blitted frame
        },
        [this, vertexHandle, indexHandle, font, transform, commands = std::move(commands)](PassContext& ctx) {
            VkCommandBuffer cmd = ctx.cmd();
            ctx.bindPipeline(pipeline_)
                .bind("fontAtlas", font, gpu::SamplerKind::LinearClamp)
                .pushConstants(transform)
                .commit();
            const VkBuffer vb = ctx.buffer(vertexHandle);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(indexHandle), 0,
                                 sizeof(ImDrawIdx) == 2 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
            for (const DrawCommand& c : commands) {
                vkCmdSetScissor(cmd, 0, 1, &c.scissor);
                vkCmdDrawIndexed(cmd, c.indexCount, 1, c.firstIndex, c.vertexOffset, 0);
            }
        });
    return target;
}

} // namespace glint::view
