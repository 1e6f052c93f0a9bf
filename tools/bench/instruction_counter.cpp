#include "instruction_counter.h"

#include <cstring>
#include <linux/perf_event.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace glint::bench {

InstructionCounter::InstructionCounter() {
    perf_event_attr attr;
    std::memset(&attr, 0, sizeof(attr));
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof(attr);
    attr.config = PERF_COUNT_HW_INSTRUCTIONS;
    attr.exclude_kernel = 1; // allowed at perf_event_paranoid 2
    attr.exclude_hv = 1;
    fd_ = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
}

InstructionCounter::~InstructionCounter() {
    if (fd_ >= 0)
        close(fd_);
}

uint64_t InstructionCounter::read() const {
    uint64_t value = 0;
    if (fd_ < 0 || ::read(fd_, &value, sizeof(value)) != static_cast<ssize_t>(sizeof(value)))
        return 0;
    return value;
}

} // namespace glint::bench
