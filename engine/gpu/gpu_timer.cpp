#include "gpu/gpu_timer.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/vk_check.h"

namespace glint::gpu {

GpuTimer::GpuTimer(Context& context, uint32_t maxRegions)
    : device_(context.device()), maxRegions_(maxRegions),
      nanosecondsPerTick_(context.properties().limits.timestampPeriod) {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &familyCount, families.data());
    const uint32_t bits = families[context.queueFamily()].timestampValidBits;
    validMask_ = bits >= 64 ? ~0ull : ((1ull << bits) - 1);

    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = maxRegions * 2;
    check(vkCreateQueryPool(device_, &info, nullptr, &pool_), "vkCreateQueryPool");
}

GpuTimer::~GpuTimer() {
    vkDestroyQueryPool(device_, pool_, nullptr);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, pool_, 0, maxRegions_ * 2);
    names_.clear();
}

uint32_t GpuTimer::begin(VkCommandBuffer cmd, std::string name) {
    if (names_.size() == maxRegions_)
        throw Error("GpuTimer: more than " + std::to_string(maxRegions_) + " regions (at '" + name + "')");
    const auto region = static_cast<uint32_t>(names_.size());
    names_.push_back(std::move(name));
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_, region * 2);
    return region;
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t region) {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_, region * 2 + 1);
}

std::vector<TimedRegion> GpuTimer::results() const {
    return *read(VK_QUERY_RESULT_WAIT_BIT);
}

std::optional<std::vector<TimedRegion>> GpuTimer::tryResults() const {
    return read(0);
}

std::optional<std::vector<TimedRegion>> GpuTimer::read(VkQueryResultFlags wait) const {
    std::vector<TimedRegion> out;
    if (names_.empty())
        return out;
    std::vector<uint64_t> ticks(names_.size() * 2);
    const VkResult result = vkGetQueryPoolResults(device_, pool_, 0, static_cast<uint32_t>(ticks.size()),
                                                  ticks.size() * sizeof(uint64_t), ticks.data(),
                                                  sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | wait);
    if (result == VK_NOT_READY)
        return std::nullopt;
    check(result, "vkGetQueryPoolResults");
    for (std::size_t i = 0; i < names_.size(); ++i) {
        TimedRegion r;
        r.name = names_[i];
        r.beginTicks = ticks[i * 2] & validMask_;
        r.endTicks = ticks[i * 2 + 1] & validMask_;
        const uint64_t delta = r.endTicks >= r.beginTicks ? r.endTicks - r.beginTicks : 0;
        r.milliseconds = static_cast<double>(delta) * nanosecondsPerTick_ * 1e-6;
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace glint::gpu
