#include "plan_checker_model.h"

namespace glint::testing::model {

using graph::Access;

namespace {

constexpr VkPipelineStageFlags2 kGraphicsStages =
    VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kTransferStages =
    VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT | VK_PIPELINE_STAGE_2_RESOLVE_BIT |
    VK_PIPELINE_STAGE_2_CLEAR_BIT;

} // namespace

VkPipelineStageFlags2 expandStages(VkPipelineStageFlags2 s) {
    if (s & VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT)
        s |= kGraphicsStages | kTransferStages | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
             VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT |
             VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    if (s & VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT)
        s |= kGraphicsStages;
    if (s & VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT)
        s |= kTransferStages;
    if (s & VK_PIPELINE_STAGE_2_PRE_RASTERIZATION_SHADERS_BIT)
        s |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
    return s;
}

VkAccessFlags2 writeBits(VkAccessFlags2 a) {
    return a & (VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

bool accessCovered(VkAccessFlags2 mask, VkAccessFlags2 access) {
    VkAccessFlags2 m = mask;
    if (m & VK_ACCESS_2_MEMORY_READ_BIT)
        m |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
             VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
             VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
             VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
             VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_HOST_READ_BIT;
    if (m & VK_ACCESS_2_MEMORY_WRITE_BIT)
        m |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
             VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
             VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT;
    if (m & VK_ACCESS_2_SHADER_READ_BIT)
        m |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    if (m & VK_ACCESS_2_SHADER_WRITE_BIT)
        m |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    return (m & access) == access;
}

AccessModel describe(Access a, graph::PassKind pass, graph::ResourceKind resource) {
    const VkPipelineStageFlags2 shader =
        pass == graph::PassKind::Compute
            ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT
            : VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    const VkPipelineStageFlags2 depthTests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    AccessModel m;
    switch (a) {
    case Access::SampledRead:
        m.op = {shader, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false};
        m.layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
        break;
    case Access::StorageRead:
        m.op = {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, false};
        m.layout = VK_IMAGE_LAYOUT_GENERAL;
        break;
    case Access::StorageWrite:
        m.op = {shader, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true};
        m.layout = VK_IMAGE_LAYOUT_GENERAL;
        break;
    case Access::StorageReadWrite:
        m.op = {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true};
        m.layout = VK_IMAGE_LAYOUT_GENERAL;
        break;
    case Access::ColorAttachment:
        m.op = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                true};
        m.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        m.attachment = true;
        break;
    case Access::DepthAttachment:
        m.op = {depthTests,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                true};
        m.layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        m.attachment = true;
        break;
    case Access::DepthRead:
        m.op = {depthTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, false};
        m.layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
        m.attachment = true;
        break;
    case Access::TransferSrc:
        m.op = {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, false};
        m.layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        break;
    case Access::TransferDst:
        m.op = {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, true};
        m.layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        break;
    case Access::UniformRead:
        m.op = {shader, VK_ACCESS_2_UNIFORM_READ_BIT, false};
        break;
    case Access::VertexRead:
        m.op = {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, false};
        break;
    case Access::IndexRead:
        m.op = {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, false};
        break;
    case Access::IndirectRead:
        m.op = {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, false};
        break;
    }
    if (resource == graph::ResourceKind::Buffer)
        m.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    m.write = m.op.write;
    return m;
}

bool needsEarlierContent(const graph::AccessDecl& a, bool initialContent) {
    switch (a.access) {
    case Access::StorageWrite:
    case Access::TransferDst:
        return a.version > 0;
    case Access::ColorAttachment:
    case Access::DepthAttachment:
        return !a.clear && (a.version > 0 || initialContent);
    default:
        return true;
    }
}

} // namespace glint::testing::model
