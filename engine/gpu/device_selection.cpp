#include "gpu/device_selection.h"

#include "core/error.h"

#include <algorithm>
#include <cctype>
#include <vulkan/vulkan.h>

namespace glint::gpu {
namespace {

int preference(DeviceKind kind) {
    switch (kind) {
    case DeviceKind::Discrete:
        return 0;
    case DeviceKind::Integrated:
        return 1;
    case DeviceKind::Virtual:
        return 2;
    case DeviceKind::Cpu:
        return 3;
    default:
        return 4;
    }
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

} // namespace

const char* deviceKindName(DeviceKind kind) {
    switch (kind) {
    case DeviceKind::Discrete:
        return "discrete";
    case DeviceKind::Integrated:
        return "integrated";
    case DeviceKind::Virtual:
        return "virtual";
    case DeviceKind::Cpu:
        return "cpu";
    default:
        return "other";
    }
}

std::string rejectionReason(const DeviceCandidate& c) {
    std::string why;
    auto add = [&](const char* reason) {
        if (!why.empty())
            why += ", ";
        why += reason;
    };
    if (c.apiVersion < VK_API_VERSION_1_3)
        add("Vulkan 1.3 not supported");
    if (!c.dynamicRendering)
        add("no dynamicRendering");
    if (!c.synchronization2)
        add("no synchronization2");
    if (!c.pushDescriptor)
        add("no VK_KHR_push_descriptor");
    if (!c.graphicsComputeQueue)
        add("no graphics+compute queue");
    return why;
}

std::size_t selectDevice(const std::vector<DeviceCandidate>& candidates, const std::string& filter) {
    const std::string wanted = lower(filter);
    std::size_t best = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const auto& c = candidates[i];
        if (!rejectionReason(c).empty())
            continue;
        if (!wanted.empty() && lower(c.name).find(wanted) == std::string::npos)
            continue;
        if (best == candidates.size() || preference(c.kind) < preference(candidates[best].kind))
            best = i;
    }
    if (best != candidates.size())
        return best;

    std::string message = filter.empty() ? "no Vulkan device is suitable for glint"
                                         : "no suitable Vulkan device matches '" + filter + "'";
    message += candidates.empty() ? " (no devices found; is a Vulkan driver installed?)" : "; devices found:";
    for (const auto& c : candidates) {
        std::string why = rejectionReason(c);
        if (why.empty() && !wanted.empty())
            why = "name does not match the filter";
        message += "\n  - " + c.name + " (" + deviceKindName(c.kind) + "): " + why;
    }
    throw Error(message);
}

} // namespace glint::gpu
