#pragma once
// What the executor checks before its first Vulkan call for a frame: every import is
// bound to a real object, and every texture and the memory plan fit the device. Plain
// data in, GraphError out (naming the resource), so the checks are testable without a
// device; deviceLimits() is the only part that asks Vulkan.
#include "graph/compiled_graph.h"
#include "graph/render_graph.h"

#include <vector>

namespace glint::gpu {
class Context;
}

namespace glint::graph {

struct DeviceLimits {
    uint32_t maxImageDimension2D = 0;
    uint32_t maxImageArrayLayers = 0;
    VkDeviceSize maxMemoryAllocationSize = 0; // one block of the memory plan
    VkDeviceSize deviceLocalBytes = 0;        // the largest device-local heap
};

DeviceLimits deviceLimits(gpu::Context& context);

// Before compiling: imports declared by shape only (no image or buffer bound) cannot run;
// texture extents and layers within the device's image limits; a texture or buffer that
// could not fit one allocation.
void checkRunnable(const RenderGraph& graph, const DeviceLimits& limits);

// On a frame that reuses the last plan, whose declarations checkRunnable passed: the one
// thing that may have changed since, the objects bound to the imports. Returns the first of
// `imports` with none bound (failUnbound reports it as checkRunnable does), or kInvalidId.
ResourceId firstUnboundImport(const RenderGraph& graph, const std::vector<ResourceId>& imports);
[[noreturn]] void failUnbound(const GraphDesc& desc, ResourceId import);

// After compiling, before allocating: every block fits one allocation, all of them the heap.
void checkMemoryPlan(const GraphDesc& desc, const CompiledGraph& plan, const DeviceLimits& limits);

} // namespace glint::graph
