#pragma once
// One frame-in-flight slot of a GraphExecutor: everything a recorded frame uses until the
// GPU has finished it. The host may record frame f while frames f-1 .. f-N+1 still run, so
// each of the N slots has its own transient memory, transient images/buffers and timestamp
// queries; a slot is only touched again once the frame that last used it has completed
// (the host's fence wait, see GraphExecutor::record).
#include "gpu/buffer.h"
#include "gpu/gpu_timer.h"
#include "gpu/image.h"
#include "gpu/memory.h"
#include "graph/compiled_graph.h"
#include "graph/graph_desc.h"
#include "graph/pass_context.h"
#include "graph/render_graph.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace glint::gpu {
class Buffer;
class Context;
} // namespace glint::gpu

namespace glint::graph {

gpu::ImageDesc imageDescFor(const ResourceDecl& decl, const ResourcePlan& plan);

// Points the entries of `imports` (PlanSnapshot::imports()) at the objects the graph has
// bound to them this frame; O(imports), no Vulkan call.
void bindImports(const RenderGraph& graph, const std::vector<ResourceId>& imports,
                 std::vector<PhysicalResource>& physical);

// The slot's uniform ring: host-visible chunks filled linearly during one frame's
// recording and rewound when the slot records its next frame (its last one completed).
class UploadRing : public FrameUploads {
public:
    UploadRing() = default;
    ~UploadRing() override;
    void begin(gpu::Context& context);
    UploadedRange upload(const void* data, VkDeviceSize bytes) override;

private:
    gpu::Context* context_ = nullptr;
    std::vector<std::unique_ptr<gpu::Buffer>> chunks_;
    std::size_t chunk_ = 0;
    VkDeviceSize offset_ = 0;
};

class FrameSlot {
public:
    FrameSlot();
    ~FrameSlot();
    FrameSlot(FrameSlot&&) noexcept;
    FrameSlot& operator=(FrameSlot&&) noexcept;

    // (Re)creates the transient resources when the plan's transient set differs from the
    // one this slot holds, and rebuilds physical() for the plan: its transients, every
    // other entry empty. Never waits: the slot's previous frame has completed by contract.
    // Returns true when it allocated.
    bool prepareTransients(gpu::Context& context, const GraphDesc& desc, const CompiledGraph& plan);
    // A timer with room for `regions` regions (recreated when too small).
    gpu::GpuTimer& timer(gpu::Context& context, uint32_t regions);
    gpu::GpuTimer* existingTimer() const { return timer_.get(); }

    // Per resource of the plan it was prepared for: the transient's image or buffer. The
    // executor binds the imports and histories into it every frame (the same entries while
    // the plan repeats), so a reused plan finds its table ready.
    std::vector<PhysicalResource>& physical() { return physical_; }

    UploadRing& uploads() { return *uploads_; }

    // The executor's number of the plan the slot was last prepared for: a frame with the
    // same plan has the same transients and table, so it skips even the signature comparison.
    bool preparedFor(uint64_t plan) const { return prepared_ && preparedPlan_ == plan; }
    void setPrepared(uint64_t plan) {
        prepared_ = true;
        preparedPlan_ = plan;
    }

    // Timestamps written by the frame recorded into this slot and not read yet.
    bool timingsPending = false;

private:
    std::string signature_;
    bool prepared_ = false;
    uint64_t preparedPlan_ = 0;
    std::vector<std::shared_ptr<gpu::MemoryBlock>> blocks_;
    // The transients, by resource id (the signature names the ids, so they hold for a plan
    // with the same signature).
    std::vector<std::pair<ResourceId, std::unique_ptr<gpu::Image>>> images_;
    std::vector<std::pair<ResourceId, std::unique_ptr<gpu::Buffer>>> buffers_;
    std::vector<PhysicalResource> physical_;
    std::unique_ptr<gpu::GpuTimer> timer_;
    std::unique_ptr<UploadRing> uploads_ = std::make_unique<UploadRing>();
};

} // namespace glint::graph
