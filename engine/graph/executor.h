#pragma once
// Runs a RenderGraph on the device: compiles it, allocates (or reuses) physical
// resources per the memory plan, records barriers, dynamic rendering and every pass with
// a GPU timestamp around it, submits, and waits. One executor lives across frames: it
// keeps the transient resources while the plan is unchanged and owns history textures.
#include "gpu/gpu_timer.h"
#include "gpu/image.h"
#include "gpu/memory.h"
#include "graph/compiled_graph.h"
#include "graph/compiler.h"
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

struct ExecuteOptions {
    bool aliasing = true; // off: every transient resource gets memory of its own (debugging)
};

struct PassTiming {
    std::string name;
    double milliseconds = 0.0;
    uint64_t beginTicks = 0;
    uint64_t endTicks = 0;
};

class GraphExecutor {
public:
    explicit GraphExecutor(gpu::Context& context);
    ~GraphExecutor();

    // Compiles, runs and waits for one frame. Throws GraphError for invalid graphs.
    const CompiledGraph& execute(const RenderGraph& graph, const ExecuteOptions& options = {});

    const CompiledGraph& plan() const { return plan_; }
    // GPU time of every executed pass of the last frame, in execution order.
    const std::vector<PassTiming>& timings() const { return timings_; }
    // GPU time of the whole last frame: first pass start to last barrier, barriers included.
    double frameMilliseconds() const { return frameMilliseconds_; }
    uint64_t frameIndex() const { return frame_; }
    // How many times transient resources were (re)allocated: stays at 1 while plans repeat.
    uint32_t allocationCount() const { return allocations_; }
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
    void allocateTransients(const RenderGraph& graph);
    void bindHistories(const RenderGraph& graph, VkCommandBuffer cmd);
    void record(const RenderGraph& graph, VkCommandBuffer cmd);

    gpu::Context& context_;
    CompiledGraph plan_;
    std::string transientSignature_;
    std::vector<std::shared_ptr<gpu::MemoryBlock>> blocks_;
    std::map<ResourceId, std::unique_ptr<gpu::Image>> transientImages_;
    std::map<ResourceId, std::unique_ptr<gpu::Buffer>> transientBuffers_;
    std::map<std::string, HistoryPair> histories_;
    std::vector<PhysicalResource> physical_;
    std::unique_ptr<gpu::GpuTimer> timer_;
    std::vector<PassTiming> timings_;
    double frameMilliseconds_ = 0.0;

    uint64_t frame_ = 0;
    uint32_t allocations_ = 0;
};

} // namespace glint::graph
