#pragma once
// Choosing a physical device is plain data in, decision out, so the rules (and their
// error messages) are unit-tested without a GPU.
#include <cstdint>
#include <string>
#include <vector>

namespace glint::gpu {

enum class DeviceKind { Discrete, Integrated, Virtual, Cpu, Other };

struct DeviceCandidate {
    std::string name;
    DeviceKind kind = DeviceKind::Other;
    uint32_t apiVersion = 0;
    bool dynamicRendering = false;
    bool synchronization2 = false;
    bool pushDescriptor = false;
    bool graphicsComputeQueue = false;
};

// Index of the chosen candidate. A non-empty filter picks the first suitable device whose
// name contains it (case-insensitive); otherwise discrete > integrated > virtual > CPU.
// Throws glint::Error listing every device found and why it was rejected.
std::size_t selectDevice(const std::vector<DeviceCandidate>& candidates, const std::string& filter);

// Empty when the candidate is usable, else the reasons it is not.
std::string rejectionReason(const DeviceCandidate& candidate);

const char* deviceKindName(DeviceKind kind);

} // namespace glint::gpu
