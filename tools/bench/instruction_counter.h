#pragma once
// Retired user-space instructions of this thread, through perf_event_open (Linux). Where
// the kernel or the container forbids it (perf_event_paranoid, seccomp, no PMU in a VM),
// available() is false and the benchmark leaves the counter out rather than guess.
#include <cstdint>

namespace glint::bench {

class InstructionCounter {
public:
    InstructionCounter();
    ~InstructionCounter();
    InstructionCounter(const InstructionCounter&) = delete;
    InstructionCounter& operator=(const InstructionCounter&) = delete;

    bool available() const { return fd_ >= 0; }
    uint64_t read() const; // 0 when not available

private:
    int fd_ = -1;
};

} // namespace glint::bench
