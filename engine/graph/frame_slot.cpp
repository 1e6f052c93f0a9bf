#include "graph/frame_slot.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/context.h"

#include <algorithm>

namespace glint::graph {
namespace {

std::string describe(const ResourceDecl& d, const ResourcePlan& p) {
    return d.name + "|" + std::to_string(int(d.kind)) + "|" + std::to_string(int(d.texture.format)) + "|" +
           std::to_string(p.extent.width) + "x" + std::to_string(p.extent.height) + "|" +
           std::to_string(p.mipLevels) + "|" + std::to_string(p.layers) + "|" + std::to_string(p.imageUsage) +
           "|" + std::to_string(p.bufferUsage) + "|" + std::to_string(d.buffer.size);
}

std::string transientSignature(const GraphDesc& desc, const CompiledGraph& plan) {
    std::string signature;
    for (const MemoryBlockPlan& b : plan.memory.blocks)
        signature += "B" + std::to_string(b.size) + ":" + std::to_string(b.memoryTypeBits) + ";";
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourcePlan& p = plan.resources[r];
        if (p.used && p.aliasable)
            signature += "#" + std::to_string(r) + ":" + describe(desc.resources[r], p) + "@" +
                         std::to_string(p.memoryBlock) + "+" + std::to_string(p.memoryOffset) + ";";
    }
    return signature;
}

} // namespace

constexpr VkDeviceSize kUploadChunkBytes = 64 * 1024;

UploadRing::~UploadRing() = default;

void UploadRing::begin(gpu::Context& context) {
    context_ = &context;
    chunk_ = 0;
    offset_ = 0;
}

UploadedRange UploadRing::upload(const void* data, VkDeviceSize bytes) {
    if (!context_)
        throw Error("render graph: uniform upload outside a recorded frame");
    if (bytes > kUploadChunkBytes)
        throw Error("render graph: a uniform upload of " + std::to_string(bytes) + " bytes exceeds " +
                    std::to_string(kUploadChunkBytes));
    const VkDeviceSize align =
        std::max<VkDeviceSize>(context_->properties().limits.minUniformBufferOffsetAlignment, 16);
    offset_ = (offset_ + align - 1) / align * align;
    if (chunk_ < chunks_.size() && offset_ + bytes > kUploadChunkBytes) {
        ++chunk_;
        offset_ = 0;
    }
    if (chunk_ == chunks_.size())
        chunks_.push_back(std::make_unique<gpu::Buffer>(
            *context_, kUploadChunkBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUsage::Upload));
    gpu::Buffer& buffer = *chunks_[chunk_];
    buffer.upload(data, bytes, offset_);
    const UploadedRange range{buffer.handle(), offset_, bytes};
    offset_ += bytes;
    return range;
}

gpu::ImageDesc imageDescFor(const ResourceDecl& decl, const ResourcePlan& plan) {
    gpu::ImageDesc d;
    d.name = decl.name;
    d.format = decl.texture.format;
    d.width = plan.extent.width;
    d.height = plan.extent.height;
    d.mipLevels = plan.mipLevels;
    d.arrayLayers = plan.layers;
    d.usage = plan.imageUsage;
    return d;
}

void bindImports(const RenderGraph& graph, const std::vector<ResourceId>& imports,
                 std::vector<PhysicalResource>& physical) {
    for (const ResourceId r : imports)
        physical[r] = {graph.importedImage(r), graph.importedBuffer(r)};
}

FrameSlot::FrameSlot() = default;
FrameSlot::~FrameSlot() = default;
FrameSlot::FrameSlot(FrameSlot&&) noexcept = default;
FrameSlot& FrameSlot::operator=(FrameSlot&&) noexcept = default;

bool FrameSlot::prepareTransients(gpu::Context& context, const GraphDesc& desc, const CompiledGraph& plan) {
    prepared_ = false; // until this preparation has succeeded (it may throw half-way)
    physical_.assign(desc.resources.size(), {});
    std::string signature = transientSignature(desc, plan);
    const bool allocate = signature != signature_; // else: same transients, keep everything
    if (allocate) {
        signature_.clear(); // what follows may throw: then nothing here matches any plan
        images_.clear();
        buffers_.clear();
        blocks_.clear();
        for (const MemoryBlockPlan& b : plan.memory.blocks)
            blocks_.push_back(
                context.allocator().allocate(b.size, b.memoryTypeBits, gpu::MemoryUsage::GpuOnly));
        for (ResourceId r = 0; r < desc.resources.size(); ++r) {
            const ResourcePlan& p = plan.resources[r];
            if (!p.used || !p.aliasable)
                continue;
            const ResourceDecl& d = desc.resources[r];
            if (d.kind == ResourceKind::Texture)
                images_.emplace_back(r, std::make_unique<gpu::Image>(context, imageDescFor(d, p),
                                                                     blocks_[p.memoryBlock], p.memoryOffset));
            else
                buffers_.emplace_back(r,
                                      std::make_unique<gpu::Buffer>(context, d.buffer.size, p.bufferUsage,
                                                                    blocks_[p.memoryBlock], p.memoryOffset));
        }
        signature_ = std::move(signature);
    }
    for (const auto& [r, image] : images_)
        physical_[r].image = image.get();
    for (const auto& [r, buffer] : buffers_)
        physical_[r].buffer = buffer.get();
    return allocate;
}

gpu::GpuTimer& FrameSlot::timer(gpu::Context& context, uint32_t regions) {
    if (!timer_ || timer_->capacity() < regions) {
        timer_ = std::make_unique<gpu::GpuTimer>(context, regions);
        timingsPending = false;
    }
    return *timer_;
}

} // namespace glint::graph
