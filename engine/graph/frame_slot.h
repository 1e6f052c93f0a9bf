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

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint::gpu {
class Buffer;
class Context;
} // namespace glint::gpu

namespace glint::graph {

gpu::ImageDesc imageDescFor(const ResourceDecl& decl, const ResourcePlan& plan);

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
    // one this slot holds. Never waits: the slot's previous frame has completed by contract.
    // Returns true when it allocated.
    bool prepareTransients(gpu::Context& context, const GraphDesc& desc, const CompiledGraph& plan);
    // A timer with room for `regions` regions (recreated when too small).
    gpu::GpuTimer& timer(gpu::Context& context, uint32_t regions);
    gpu::GpuTimer* existingTimer() const { return timer_.get(); }

    gpu::Image* image(ResourceId id) const;
    gpu::Buffer* buffer(ResourceId id) const;

    UploadRing& uploads() { return *uploads_; }

    // The planKey() of the plan the transients were last prepared for: a frame with the same
    // key has the same transients, so it skips even the signature comparison.
    bool preparedFor(uint64_t key) const { return prepared_ && preparedKey_ == key; }
    void setPrepared(uint64_t key) {
        prepared_ = true;
        preparedKey_ = key;
    }

    // Timestamps written by the frame recorded into this slot and not read yet.
    bool timingsPending = false;

private:
    std::string signature_;
    bool prepared_ = false;
    uint64_t preparedKey_ = 0;
    std::vector<std::shared_ptr<gpu::MemoryBlock>> blocks_;
    std::map<ResourceId, std::unique_ptr<gpu::Image>> images_;
    std::map<ResourceId, std::unique_ptr<gpu::Buffer>> buffers_;
    std::unique_ptr<gpu::GpuTimer> timer_;
    std::unique_ptr<UploadRing> uploads_ = std::make_unique<UploadRing>();
};

} // namespace glint::graph
