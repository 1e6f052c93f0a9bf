// Hi-Z tracing (Uludag, GPU Pro 5) with the fixes Sugu Lee describes in Part 2 of the
// article's series: the cross offset is 1/128 of a pixel (64x for the first push out of the
// start cell); the ray runs from o (start) to o + d (where it leaves the screen), so
// every component stays <= 1; the minimum depth is read at the cell centre; the
// thickness test applies at level 0 only; rays toward the camera can be traced
// backward (never advance to the depth plane, a cell nearer than the ray is a crossing).
#ifndef GLINT_SSR_HIZ_GLSL
#define GLINT_SSR_HIZ_GLSL

#include "ssr_common.glsl"
#include "ssr_depth_plane.glsl"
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

// The depth-plane test of the texel the ray (o + d t) was in just before the level-0
// texel holding p: the ray entered p's texel through the side it reaches last, so that
// side's neighbour is the one before. Two fetches (its depth and normal), on a candidate
// only. True when the ray crosses that texel's surface plane inside it, at `crossing`.
bool previousTexelCrossing(vec3 o, vec3 d, vec3 p, out vec3 crossing) {
    crossing = p;
    vec2 size = frame.viewport.xy;
    vec2 texel = floor(p.xy * size);
    vec2 entry = (texel + vec2(d.x < 0.0 ? 1.0 : 0.0, d.y < 0.0 ? 1.0 : 0.0)) / size;
    vec2 tEntry =
        vec2(d.x != 0.0 ? (entry.x - o.x) / d.x : -1e30, d.y != 0.0 ? (entry.y - o.y) / d.y : -1e30);
    bool acrossX = tEntry.x >= tEntry.y;
    ivec2 previous = ivec2(texel) - (acrossX ? ivec2(d.x > 0.0 ? 1 : -1, 0) : ivec2(0, d.y > 0.0 ? 1 : -1));
    if (any(lessThan(previous, ivec2(0))) || any(greaterThanEqual(previous, ivec2(size))))
        return false;
    float tBack = max(tEntry.x, tEntry.y);
    float onePixel = 1.0 / max(max(abs(d.x) * size.x, abs(d.y) * size.y), 1e-12);
    vec3 front = o + d * max(tBack - onePixel, 0.0);
    vec3 back = o + d * tBack;
    return crossesTexelPlane(front, back, previous, texelFetch(depthTexture, previous, 0).r, crossing);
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
    // The depth-plane test (ssr_depth_plane.glsl) is armed while the ray is in front of
    // what it passes and fires once when it is next found far behind a texel or over the
    // background: then the texel before that one may hold a surface seen edge-on.
    bool planeArmed = false;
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
        bool tooThick = level == 0 && p.z > cellMinZ && beyondThickness(p.z, cellMinZ, window);
        if (kDepthPlaneTest && planeArmed && (tooThick || cellMinZ >= 1.0)) {
            planeArmed = false;
            if (previousTexelCrossing(o, d, p, hit))
                return true;
        }
        planeArmed = planeArmed || (cellMinZ < 1.0 && p.z < cellMinZ);
        vec2 newCell = cellOf(advanced.xy, cellCount);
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
