#include "graph/executor.h"

#include "core/log.h"
#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/format.h"
#include "graph/detail/access_info.h"
#include "graph/detail/executor_checks.h"
#include "graph/detail/plan_snapshot.h"

#include <algorithm>

namespace glint::graph {
namespace {

VkImageSubresourceRange rangeOf(const gpu::Image& image, uint32_t baseMip, uint32_t mipCount) {
    return {gpu::aspectFlags(image.desc().format), baseMip, mipCount, 0, image.desc().arrayLayers};
}

void recordBarriers(VkCommandBuffer cmd, const BarrierBatch& batch,
                    const std::vector<PhysicalResource>& physical) {
    if (batch.empty())
        return;
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (const ImageBarrier& b : batch.images) {
        const gpu::Image& image = *physical[b.resource].image;
        images.push_back(gpu::imageBarrier({.image = image.handle(),
                                            .range = rangeOf(image, b.baseMip, b.mipCount),
                                            .srcStage = b.srcStage,
                                            .srcAccess = b.srcAccess,
                                            .dstStage = b.dstStage,
                                            .dstAccess = b.dstAccess,
                                            .oldLayout = b.oldLayout,
                                            .newLayout = b.newLayout}));
    }
    for (const BufferBarrier& b : batch.buffers)
        buffers.push_back(gpu::bufferBarrier({.buffer = physical[b.resource].buffer->handle(),
                                              .srcStage = b.srcStage,
                                              .srcAccess = b.srcAccess,
                                              .dstStage = b.dstStage,
                                              .dstAccess = b.dstAccess}));
    gpu::cmdBarriers(cmd, images, buffers);
}

// A history's identity across frames: its name (unique per graph) and its shape. Usage
// flags are not part of it: they follow this frame's accesses, and a frame that adds a
// copy of `current` must not zero the history.
std::string historyShape(const ResourceDecl& d, const ResourcePlan& p) {
    return std::to_string(int(d.texture.format)) + "|" + std::to_string(p.extent.width) + "x" +
           std::to_string(p.extent.height) + "|" + std::to_string(p.mipLevels) + "|" +
           std::to_string(p.layers);
}

// Every usage the device supports for the format (optimal tiling), plus what the plan needs:
// later frames may access the history differently without recreating its images.
VkImageUsageFlags historyUsage(const gpu::Context& context, VkFormat format, VkImageUsageFlags planned) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    const VkFormatFeatureFlags f = props.optimalTilingFeatures;
    VkImageUsageFlags usage = planned | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (f & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)
        usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    if (f & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)
        usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    if (f & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT)
        usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (f & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)
        usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (f & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)
        usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    return usage;
}

bool planWrites(const GraphDesc& desc, const CompiledGraph& plan, ResourceId resource) {
    for (const PassPlan& p : plan.passes)
        for (const AccessDecl& a : desc.passes[p.pass].accesses)
            if (a.resource == resource && isWrite(a.access))
                return true;
    return false;
}

} // namespace

GraphExecutor::GraphExecutor(gpu::Context& context, uint32_t framesInFlight)
    : context_(context), snapshot_(std::make_unique<PlanSnapshot>()),
      limits_(std::make_unique<DeviceLimits>(deviceLimits(context))) {
    if (framesInFlight == 0)
        throw GraphError("GraphExecutor: framesInFlight must be at least 1");
    slots_.resize(framesInFlight); // empty until a frame uses them
}
GraphExecutor::~GraphExecutor() = default;

gpu::Image* GraphExecutor::physicalImage(ResourceId id) const {
    return physical_ && id < physical_->size() ? (*physical_)[id].image : nullptr;
}

void GraphExecutor::bindHistories(const RenderGraph& graph, VkCommandBuffer cmd) {
    const GraphDesc& desc = graph.desc();
    for (ResourceId previous = 0; previous < desc.resources.size(); ++previous) {
        const ResourceId current = desc.resources[previous].historyOf;
        if (current == kInvalidId)
            continue;
        const ResourceDecl& decl = desc.resources[current];
        gpu::ImageDesc imageDesc = imageDescFor(decl, plan_.resources[current]);
        HistoryPair& pair = histories_[decl.name]; // names are unique per graph (the compiler checks)
        const std::string signature = historyShape(decl, plan_.resources[current]);
        const VkImageUsageFlags needed = plan_.resources[current].imageUsage;
        if (pair.signature != signature || (pair.usage & needed) != needed) {
            // A new shape starts a new history (zeroed); usage is the union over frames.
            pair.usage = historyUsage(context_, decl.texture.format, needed | pair.usage);
            imageDesc.usage = pair.usage;
            retireHistory(pair);
            pair.images[0] = std::make_unique<gpu::Image>(context_, imageDesc);
            pair.images[1] = std::make_unique<gpu::Image>(context_, imageDesc);
            pair.signature = signature;
            pair.initialized = false;
            pair.currentWritten = false;
        } else if (pair.currentWritten) {
            std::swap(pair.images[0], pair.images[1]); // last frame's current becomes this frame's previous
        }
        // A frame that does not write `current` leaves the history as it was: no swap next frame.
        pair.currentWritten = planWrites(desc, plan_, current);
        (*physical_)[current].image = pair.images[0].get();
        (*physical_)[previous].image = pair.images[1].get();
        if (pair.initialized)
            continue;
        // First frame: the history holds zeros, in the layout the plan expects it in.
        gpu::Image& image = *pair.images[1];
        const VkImageSubresourceRange range = image.fullRange();
        gpu::cmdBarrier(cmd, {.image = image.handle(),
                              .range = range,
                              .dstStage = VK_PIPELINE_STAGE_2_CLEAR_BIT,
                              .dstAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
        if (gpu::isDepthFormat(image.desc().format)) {
            VkClearDepthStencilValue zero{0.0f, 0};
            vkCmdClearDepthStencilImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1,
                                        &range);
        } else {
            VkClearColorValue zero{};
            vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        }
        gpu::cmdBarrier(cmd, {.image = image.handle(),
                              .range = range,
                              .srcStage = VK_PIPELINE_STAGE_2_CLEAR_BIT,
                              .srcAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              .dstStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                              .dstAccess = VK_ACCESS_2_MEMORY_READ_BIT,
                              .oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                              .newLayout = decl.historyLayout});
        pair.initialized = true;
    }
}

void GraphExecutor::retireHistory(HistoryPair& pair) {
    // Frames still in flight may use the old pair: keep it until their slots come round.
    for (auto& image : pair.images)
        if (image)
            retired_.push_back({frame_ + slots_.size(), std::move(image)});
}

void GraphExecutor::releaseRetired() {
    std::erase_if(retired_, [&](const Retired& r) { return r.releaseAtFrame <= frame_; });
}

void GraphExecutor::recordCommands(const RenderGraph& graph, VkCommandBuffer cmd, gpu::GpuTimer& timer,
                                   UploadRing& uploads) {
    const GraphDesc& desc = graph.desc();
    uploads.begin(context_);
    timer.reset(cmd);
    const uint32_t frameRegion = timer.begin(cmd, "frame");
    bindHistories(graph, cmd);
    std::vector<uint32_t> regions;
    for (const PassPlan& plan : plan_.passes) {
        const PassDecl& pass = desc.passes[plan.pass];
        recordBarriers(cmd, plan.barriers, *physical_);
        regions.push_back(timer.begin(cmd, pass.name));
        const bool rendering = pass.kind == PassKind::Graphics && !plan.attachments.empty();
        if (rendering) {
            std::vector<VkRenderingAttachmentInfo> colors;
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            bool hasDepth = false;
            for (const AttachmentPlan& a : plan.attachments) {
                VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                info.imageView = (*physical_)[a.resource].image->mipView(a.mip);
                info.imageLayout = a.layout;
                info.loadOp = a.load;
                info.storeOp = a.store;
                if (a.depth) {
                    info.clearValue.depthStencil = {a.clear.depth, 0};
                    depth = info;
                    hasDepth = true;
                } else {
                    std::copy(a.clear.color, a.clear.color + 4, info.clearValue.color.float32);
                    colors.push_back(info);
                }
            }
            VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
            info.renderArea = {{0, 0}, {plan.renderExtent.width, plan.renderExtent.height}};
            info.layerCount = 1;
            info.colorAttachmentCount = static_cast<uint32_t>(colors.size());
            info.pColorAttachments = colors.data();
            info.pDepthAttachment = hasDepth ? &depth : nullptr;
            vkCmdBeginRendering(cmd, &info);
            const VkViewport viewport{0, 0, float(plan.renderExtent.width), float(plan.renderExtent.height),
                                      0, 1};
            const VkRect2D scissor{{0, 0}, {plan.renderExtent.width, plan.renderExtent.height}};
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
        }
        PassContext ctx(context_, cmd, *physical_, pass, &uploads);
        if (const PassExecute fn = graph.executeFn(plan.pass))
            fn(ctx);
        if (rendering)
            vkCmdEndRendering(cmd);
        timer.end(cmd, regions.back());
    }
    recordBarriers(cmd, plan_.finalBarriers, *physical_);
    timer.end(cmd, frameRegion);
}

void GraphExecutor::prepare(const RenderGraph& graph, const ExecuteOptions& options, uint32_t slotIndex) {
    const GraphDesc& desc = graph.desc();
    CompileOptions compileOptions;
    compileOptions.aliasing = options.aliasing;
    // Same declarations as the last compiled frame: the same plan, and the same verdict of
    // checkRunnable and checkMemoryPlan (which depend only on the declarations, the plan and
    // this executor's device). Only the objects bound to the imports may have changed.
    planReused_ = snapshot_->matches(desc, compileOptions);
    if (planReused_) {
        ++reusedPlans_;
        if (const ResourceId unbound = firstUnboundImport(graph, snapshot_->imports()); unbound != kInvalidId)
            failUnbound(desc, unbound); // before any Vulkan object is made for this frame
    } else {
        checkRunnable(graph, *limits_); // before any Vulkan object is made for this frame
        snapshot_->forget();
        compiler_.compile(
            desc, compileOptions,
            [&](ResourceId, const ResourceDecl& decl, const ResourcePlan& plan) {
                const VkMemoryRequirements req =
                    decl.kind == ResourceKind::Texture
                        ? gpu::Image::memoryRequirements(context_, imageDescFor(decl, plan))
                        : gpu::Buffer::memoryRequirements(context_, decl.buffer.size, plan.bufferUsage);
                return MemoryRequirements{req.size, req.alignment, req.memoryTypeBits};
            },
            plan_);
        checkMemoryPlan(desc, plan_, *limits_);
        snapshot_->save(desc, compileOptions);
        ++planNumber_;
        ++compiledPlans_;
    }
    FrameSlot& slot = slots_[slotIndex];
    if (!slot.preparedFor(planNumber_)) {
        if (slot.prepareTransients(context_, desc, plan_))
            ++allocations_;
        slot.setPrepared(planNumber_);
    }
    // The slot's table keeps the transients of its plan; imports (and histories, in
    // bindHistories) are bound every frame.
    physical_ = &slot.physical();
    bindImports(graph, snapshot_->imports(), *physical_);
}

bool GraphExecutor::readTimings(FrameSlot& slot, bool wait) {
    gpu::GpuTimer* timer = slot.existingTimer();
    if (!slot.timingsPending || !timer)
        return false;
    std::optional<std::vector<gpu::TimedRegion>> regions = wait ? timer->results() : timer->tryResults();
    if (!regions || regions->empty())
        return false;
    slot.timingsPending = false;
    timings_.clear();
    frameMilliseconds_ = regions->front().milliseconds; // region 0 spans the frame
    timings_.assign(regions->begin() + 1, regions->end());
    return true;
}

bool GraphExecutor::collectTimings() {
    return readTimings(slots_[lastSlot_], false);
}

const CompiledGraph& GraphExecutor::record(const RenderGraph& graph, VkCommandBuffer cmd,
                                           const ExecuteOptions& options) {
    const auto slotIndex = static_cast<uint32_t>(frame_ % slots_.size());
    FrameSlot& slot = slots_[slotIndex];
    releaseRetired(); // every frame older than framesInFlight has completed (the contract)
    // The slot's previous frame has completed (the caller's contract): keep its times
    // before the queries are reset for this frame.
    readTimings(slot, false);
    prepare(graph, options, slotIndex);
    const auto regionsNeeded = static_cast<uint32_t>(plan_.passes.size() + 1); // + the whole frame
    gpu::GpuTimer& timer = slot.timer(context_, regionsNeeded);
    recordCommands(graph, cmd, timer, slot.uploads());
    slot.timingsPending = true;
    lastSlot_ = slotIndex;
    ++frame_;
    return plan_;
}

const CompiledGraph& GraphExecutor::execute(const RenderGraph& graph, const ExecuteOptions& options) {
    retired_.clear(); // execute() runs with nothing in flight
    prepare(graph, options, 0);
    FrameSlot& slot = slots_[0];
    const auto regionsNeeded = static_cast<uint32_t>(plan_.passes.size() + 1); // + the whole frame
    gpu::GpuTimer& timer = slot.timer(context_, regionsNeeded);
    context_.submitAndWait([&](VkCommandBuffer cmd) { recordCommands(graph, cmd, timer, slot.uploads()); });
    slot.timingsPending = true;
    lastSlot_ = 0;
    readTimings(slot, true);
    ++frame_;
    return plan_;
}

} // namespace glint::graph
