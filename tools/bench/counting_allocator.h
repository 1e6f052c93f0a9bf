#pragma once
// Counts every heap allocation the process makes through operator new (the benchmark
// binary replaces the global allocation functions; counting_allocator.cpp). The counters
// are per thread, so Google Benchmark's own threads do not disturb a measurement.
#include <cstdint>

namespace glint::bench {

struct AllocationCount {
    uint64_t allocations = 0;
    uint64_t bytes = 0;
};

// Allocations made by this thread since the program started.
AllocationCount allocationsSoFar();

} // namespace glint::bench
