#pragma once
// Per-region GPU timing with timestamp queries. On lavapipe the timestamps are CPU time,
// so tests check only that they are ordered; durations come from benchmarks.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;

struct TimedRegion {
    std::string name;
    uint64_t beginTicks = 0;
    uint64_t endTicks = 0;
    double milliseconds = 0.0;
};

class GpuTimer {
public:
    GpuTimer(Context& context, uint32_t maxRegions);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    // Call once per command buffer, outside any rendering, before the first begin().
    void reset(VkCommandBuffer cmd);
    uint32_t begin(VkCommandBuffer cmd, std::string name);
    void end(VkCommandBuffer cmd, uint32_t region);
    // Reads the regions recorded since reset(); the command buffer must have completed.
    std::vector<TimedRegion> results() const;
    // The same without waiting: empty when the GPU has not written every timestamp yet
    // (frames in flight read a slot's times only once its frame has completed).
    std::optional<std::vector<TimedRegion>> tryResults() const;
    uint32_t capacity() const { return maxRegions_; }

private:
    std::optional<std::vector<TimedRegion>> read(VkQueryResultFlags wait) const;
    VkDevice device_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    uint32_t maxRegions_;
    double nanosecondsPerTick_;
    uint64_t validMask_;
    std::vector<std::string> names_;
};

} // namespace glint::gpu
