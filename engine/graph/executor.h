#pragma once
// Runs a RenderGraph on the device: compiles it, allocates (or reuses) physical
// resources per the memory plan, records barriers, dynamic rendering and every pass with
// a GPU timestamp around it. record() writes the frame into a command buffer the host
// owns and submits; execute() is the convenience that records, submits and waits. One
// executor lives across frames: it keeps the transient resources while the plan is
// unchanged, one set per frame-in-flight slot, and owns history textures.
#include "gpu/gpu_timer.h"
#include "gpu/image.h"
#include "gpu/memory.h"
#include "graph/compiled_graph.h"
#include "graph/compiler.h"
#include "graph/frame_slot.h"
#include "graph/pass_context.h"
#include "graph/render_graph.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint::gpu {
class Buffer;
class Context;
} // namespace glint::gpu

namespace glint::graph {

class PlanSnapshot;  // graph/detail/plan_snapshot.h
struct DeviceLimits; // graph/detail/executor_checks.h

struct ExecuteOptions {
    bool aliasing = true; // off: every transient resource gets memory of its own (debugging)
};

// One pass's GPU time: the timer's region, named after the pass.
using PassTiming = gpu::TimedRegion;

constexpr uint32_t kDefaultFramesInFlight = 2;

class GraphExecutor {
public:
    explicit GraphExecutor(gpu::Context& context, uint32_t framesInFlight = kDefaultFramesInFlight);
    ~GraphExecutor();

    // Records one whole frame (history set-up, barriers, passes, timestamps, the final
    // barriers that leave imported resources as declared) into `cmd`, which the host has
    // begun and will end and submit. It never waits on the GPU. The frame uses slot
    // frameIndex() % framesInFlight(); contract: the frame recorded framesInFlight() frames
    // earlier has completed (the host waited on its fence), since this one reuses that
    // slot's transient memory and timestamp queries. Throws GraphError for invalid graphs.
    const CompiledGraph& record(const RenderGraph& graph, VkCommandBuffer cmd,
                                const ExecuteOptions& options = {});
    // Compiles, runs and waits for one frame on the context's queue (record + submit +
    // wait). It always uses slot 0, so call it only while no record()ed frame is in flight.
    const CompiledGraph& execute(const RenderGraph& graph, const ExecuteOptions& options = {});

    uint32_t framesInFlight() const { return static_cast<uint32_t>(slots_.size()); }

    const CompiledGraph& plan() const { return plan_; }
    // GPU time of every pass of the last completed frame whose times were read, in
    // execution order: execute()'s frame, or for record() the slot's previous frame
    // (read when the slot is recorded again) or whatever collectTimings() read.
    const std::vector<PassTiming>& timings() const { return timings_; }
    // GPU time of the whole last frame: first pass start to last barrier, barriers included.
    double frameMilliseconds() const { return frameMilliseconds_; }
    // Frames recorded so far (the next frame's index).
    uint64_t frameIndex() const { return frame_; }
    // Reads the times of the newest recorded frame if the GPU has finished it (no wait).
    // Returns false when it has not.
    bool collectTimings();
    // How many times a slot's transient resources were (re)allocated: while plans repeat it
    // stays at the number of slots used (1 with execute() alone).
    uint32_t allocationCount() const { return allocations_; }
    // Whether the last frame reused the previous frame's plan: its declarations and options
    // equalled those of the last compiled frame, field by field, so nothing was compiled or
    // checked again (and the transients stayed).
    bool planReused() const { return planReused_; }
    // Frames so far that reused the plan / that compiled one.
    uint64_t reusedPlanCount() const { return reusedPlans_; }
    uint64_t compiledPlanCount() const { return compiledPlans_; }
    // The physical image behind a texture in the last frame (for tests and tools).
    gpu::Image* physicalImage(ResourceId id) const;

private:
    struct HistoryPair {
        std::string signature; // shape only: see historyShape() in executor.cpp
        VkImageUsageFlags usage = 0;
        bool currentWritten = false; // by the last frame: swap before the next one
        std::unique_ptr<gpu::Image> images[2];
        bool initialized = false;
    };
    void prepare(const RenderGraph& graph, const ExecuteOptions& options, uint32_t slot);
    void bindHistories(const RenderGraph& graph, VkCommandBuffer cmd);
    void recordCommands(const RenderGraph& graph, VkCommandBuffer cmd, gpu::GpuTimer& timer,
                        UploadRing& uploads);
    bool readTimings(FrameSlot& slot, bool wait);
    void retireHistory(HistoryPair& pair);
    void releaseRetired();

    gpu::Context& context_;
    GraphCompiler compiler_; // keeps its storage: a recompile of a same-shape graph allocates nothing
    CompiledGraph plan_;
    // The declarations plan_ was compiled from (forgotten while a compile is under way, so
    // nothing matches after one that threw).
    std::unique_ptr<PlanSnapshot> snapshot_;
    std::unique_ptr<DeviceLimits> limits_; // asked once: they do not change
    uint64_t planNumber_ = 0;              // of plan_, counting compiles: what slots are prepared for
    bool planReused_ = false;
    uint64_t reusedPlans_ = 0;
    uint64_t compiledPlans_ = 0;
    std::vector<FrameSlot> slots_;
    uint32_t lastSlot_ = 0;
    std::map<std::string, HistoryPair> histories_;
    // History images replaced while frames that used them may still be in flight.
    struct Retired {
        uint64_t releaseAtFrame;
        std::unique_ptr<gpu::Image> image;
    };
    std::vector<Retired> retired_;
    std::vector<PhysicalResource>* physical_ = nullptr; // the table of the last prepared frame's slot
    std::vector<PassTiming> timings_;
    double frameMilliseconds_ = 0.0;

    uint64_t frame_ = 0;
    uint32_t allocations_ = 0;
};

} // namespace glint::graph
