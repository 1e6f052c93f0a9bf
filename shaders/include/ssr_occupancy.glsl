// Wave-level early exit, FidelityFX SSSR's "minimum traversal occupancy": a subgroup
// whose tracing lanes have dwindled to a few runs as long as its slowest ray while most
// lanes idle. When fewer than kMinTraceOccupancy lanes are still tracing, the rest stop
// and report a miss (the environment fallback). The count is over the lanes that started
// tracing: a subgroup that began with fewer lanes (the edge of a reflective surface)
// stops only once one of them has finished, not at once.
#ifndef GLINT_SSR_OCCUPANCY_GLSL
#define GLINT_SSR_OCCUPANCY_GLSL

#extension GL_KHR_shader_subgroup_ballot : require

// Specialization constant 9 (SsrSettings::minTraceOccupancy); 0: off (the test folds away).
layout(constant_id = 9) const uint kMinTraceOccupancy = 0u;

// Set by the caller before the first trace: min(kMinTraceOccupancy, lanes that trace).
uint traceOccupancyFloor = 0u;

void beginOccupancyCount() {
    if (kMinTraceOccupancy > 0u)
        traceOccupancyFloor = min(kMinTraceOccupancy, subgroupBallotBitCount(subgroupBallot(true)));
}

// Called at the top of every tracer iteration by the lanes still in their loop.
bool occupancyTooLow() {
    if (kMinTraceOccupancy == 0u)
        return false;
    return subgroupBallotBitCount(subgroupBallot(true)) < traceOccupancyFloor;
}

#endif
