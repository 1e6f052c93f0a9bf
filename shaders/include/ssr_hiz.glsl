// Hi-Z tracing (Uludag, GPU Pro 5) with the fixes Sugu Lee describes in Part 2 of the
// article's series: the cross offset is 1/128 of a pixel (64x for the first push out of the
// start cell); the ray runs from o (start) to o + d (where it leaves the screen), so
// every component stays <= 1; the minimum depth is read at the cell centre; the
// thickness test applies at level 0 only; rays toward the camera can be traced
// backward (never advance to the depth plane, a cell nearer than the ray is a crossing).
#ifndef GLINT_SSR_HIZ_GLSL
#define GLINT_SSR_HIZ_GLSL

#include "ssr_common.glsl"
#include "ssr_occupancy.glsl"

layout(set = 0, binding = 8) uniform sampler2D hizTexture; // R32F min-depth pyramid

// Level sizes follow Vulkan's mip rule (floor, at least 1) from the screen size; computed
// rather than queried with textureSize(), which returned wrong sizes for a dynamic level
// on lavapipe (Mesa 22.3).
vec2 cellCountAt(int level) {
    return vec2(max(ivec2(1), ivec2(frame.viewport.xy) >> level));
}
vec2 cellOf(vec2 uv, vec2 cellCount) {
    return floor(uv * cellCount);
}

vec3 intersectDepthPlane(vec3 o, vec3 d, float t) {
    return o + d * t;
}

vec3 intersectCellBoundary(vec3 o, vec3 d, vec2 cell, vec2 cellCount, vec2 crossStep, vec2 crossOffset) {
    vec2 boundary = (cell + crossStep) / cellCount + crossOffset;
    vec2 delta = (boundary - o.xy) / d.xy;
    return intersectDepthPlane(o, d, min(delta.x, delta.y));
}

float minimumDepthAt(vec2 cell, vec2 cellCount, int level) {
    ivec2 c = clamp(ivec2(cell), ivec2(0), ivec2(cellCount) - 1); // the cell centre's texel
    return texelFetch(hizTexture, c, level).r;
}

// Returns true on a hit, with the hit position in `hit`.
bool traceHiZ(SsrRay ray, int maxIterations, HitWindow window, int startLevel, int stopLevel, out vec3 hit,
              inout uint samples) {
    int maxLevel = findMSB(max(int(frame.viewport.x), int(frame.viewport.y))); // full chain
    startLevel = min(startLevel, maxLevel);
    vec2 crossStep = vec2(ray.directionTS.x >= 0.0 ? 1.0 : -1.0, ray.directionTS.y >= 0.0 ? 1.0 : -1.0);
    vec2 crossOffset = crossStep * frame.viewport.zw / 128.0;
    crossStep = clamp(crossStep, 0.0, 1.0);

    vec3 o = ray.positionTS;
    vec3 d = ray.directionTS * ray.maxDistance;
    float minZ = o.z;
    float maxZ = o.z + d.z;
    float deltaZ = maxZ - minZ;
    bool backward = d.z < 0.0;
    float rayDir = backward ? -1.0 : 1.0;

    vec2 startCellCount = cellCountAt(startLevel);
    vec3 p = intersectCellBoundary(o, d, cellOf(o.xy, startCellCount), startCellCount, crossStep,
                                   crossOffset * 64.0);

    int level = startLevel;
    int iteration = 0;
    while (level >= stopLevel && p.z * rayDir <= maxZ * rayDir && iteration < maxIterations) {
        if (occupancyTooLow()) {
            hit = p;
            return false;
        }
        vec2 cellCount = cellCountAt(level);
        vec2 oldCell = cellOf(p.xy, cellCount);
        float cellMinZ = minimumDepthAt(oldCell, cellCount, level);
        samples++;
        vec3 advanced =
            (cellMinZ > p.z && !backward) ? intersectDepthPlane(o, d, (cellMinZ - minZ) / deltaZ) : p;
        vec2 newCell = cellOf(advanced.xy, cellCount);
        bool tooThick = level == 0 && p.z > cellMinZ && beyondThickness(p.z, cellMinZ, window);
        // A cell of background only (min depth 1) holds nothing to hit: always move on.
        bool crossed =
            (backward && cellMinZ > p.z) || tooThick || cellMinZ >= 1.0 || any(notEqual(oldCell, newCell));

        p = crossed ? intersectCellBoundary(o, d, oldCell, cellCount, crossStep, crossOffset) : advanced;
        level = crossed ? min(maxLevel, level + 1) : level - 1;
        ++iteration;
    }
    hit = p;
    return level < stopLevel;
}

#endif
