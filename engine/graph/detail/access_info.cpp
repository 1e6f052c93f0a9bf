#include "graph/detail/access_info.h"

namespace glint::graph {

const char* accessName(Access a) {
    switch (a) {
    case Access::SampledRead:
        return "sampled-read";
    case Access::StorageRead:
        return "storage-read";
    case Access::StorageWrite:
        return "storage-write";
    case Access::StorageReadWrite:
        return "storage-read-write";
    case Access::ColorAttachment:
        return "color-attachment";
    case Access::DepthAttachment:
        return "depth-attachment";
    case Access::DepthRead:
        return "depth-read";
    case Access::TransferSrc:
        return "transfer-src";
    case Access::TransferDst:
        return "transfer-dst";
    case Access::UniformRead:
        return "uniform-read";
    case Access::VertexRead:
        return "vertex-read";
    case Access::IndexRead:
        return "index-read";
    case Access::IndirectRead:
        return "indirect-read";
    }
    return "?";
}

bool validFor(Access a, ResourceKind r) {
    switch (a) {
    case Access::SampledRead:
    case Access::ColorAttachment:
    case Access::DepthAttachment:
    case Access::DepthRead:
        return r == ResourceKind::Texture;
    case Access::UniformRead:
    case Access::VertexRead:
    case Access::IndexRead:
    case Access::IndirectRead:
        return r == ResourceKind::Buffer;
    default:
        return true;
    }
}

namespace {

constexpr AccessInfo computeAccessInfo(Access a, PassKind pass, ResourceKind resource) {
    const VkPipelineStageFlags2 shaderStage =
        pass == PassKind::Compute
            ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT
            : (VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    const bool buffer = resource == ResourceKind::Buffer;
    AccessInfo i;
    i.write = a == Access::StorageWrite || a == Access::StorageReadWrite || a == Access::ColorAttachment ||
              a == Access::DepthAttachment || a == Access::TransferDst; // isWrite(), at compile time
    switch (a) {
    case Access::SampledRead:
        i.stage = shaderStage;
        i.access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
        // One read-only layout (core in 1.3) for color and depth: a pass may sample a
        // depth buffer it also depth-tests against.
        i.layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_SAMPLED_BIT;
        break;
    case Access::StorageRead:
    case Access::StorageWrite:
    case Access::StorageReadWrite:
        i.stage = shaderStage;
        i.access = a == Access::StorageRead ? VK_ACCESS_2_SHADER_STORAGE_READ_BIT
                   : a == Access::StorageWrite
                       ? VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT
                       : (VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        i.layout = VK_IMAGE_LAYOUT_GENERAL;
        i.imageUsage = VK_IMAGE_USAGE_STORAGE_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        break;
    case Access::ColorAttachment:
        i.stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        i.access = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        i.layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        break;
    case Access::DepthAttachment:
        i.stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        i.access =
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        i.layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        break;
    case Access::DepthRead:
        i.stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        i.access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
        i.layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        break;
    case Access::TransferSrc:
        i.stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        i.access = VK_ACCESS_2_TRANSFER_READ_BIT;
        i.layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
        break;
    case Access::TransferDst:
        i.stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        i.access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        i.layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        i.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        break;
    case Access::UniformRead:
        i.stage = shaderStage;
        i.access = VK_ACCESS_2_UNIFORM_READ_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
        break;
    case Access::VertexRead:
        i.stage = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT;
        i.access = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        break;
    case Access::IndexRead:
        i.stage = VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
        i.access = VK_ACCESS_2_INDEX_READ_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
        break;
    case Access::IndirectRead:
        i.stage = VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
        i.access = VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
        i.bufferUsage = VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
        break;
    }
    if (buffer)
        i.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    return i;
}

constexpr AccessInfoTable buildTable() {
    AccessInfoTable t{};
    for (std::size_t a = 0; a < kAccessCount; ++a)
        for (std::size_t p = 0; p < kPassKindCount; ++p)
            for (std::size_t r = 0; r < kResourceKindCount; ++r)
                t.entries[a][p][r] = computeAccessInfo(static_cast<Access>(a), static_cast<PassKind>(p),
                                                       static_cast<ResourceKind>(r));
    return t;
}

} // namespace

constinit const AccessInfoTable kAccessInfoTable = buildTable();

} // namespace glint::graph

namespace glint::graph {

ImportedState ImportedState::leftForTransferRead() {
    ImportedState s;
    s.hasContent = false;
    s.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    s.finalAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
    return s;
}

ImportedState ImportedState::hostWritten() {
    ImportedState s;
    s.initialStage = VK_PIPELINE_STAGE_2_HOST_BIT;
    s.initialAccess = VK_ACCESS_2_HOST_WRITE_BIT;
    return s;
}

ImportedState ImportedState::readByHost() {
    ImportedState s;
    s.finalStage = VK_PIPELINE_STAGE_2_HOST_BIT;
    s.finalAccess = VK_ACCESS_2_HOST_READ_BIT;
    return s;
}

} // namespace glint::graph
