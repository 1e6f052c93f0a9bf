// The seed's linear tracer, in its three loop versions. All three take the same samples
// in the same order and stop at the same limit, so they return the same hit: v1 and v2
// mask the up-to-three samples of the last batch that lie past the limit (the seed's
// listing lets them through, which would make the versions differ).
#ifndef GLINT_SSR_LINEAR_GLSL
#define GLINT_SSR_LINEAR_GLSL

#include "ssr_common.glsl"

struct LinearTrace {
    vec3 start; // first sample: one step out (no self-intersection)
    vec3 step;  // one pixel along the major axis
    int limit;  // samples to take: to the screen border, at most maxIterations
};

LinearTrace setUpLinearTrace(SsrRay ray, int maxIterations) {
    vec3 end = ray.positionTS + ray.directionTS * ray.maxDistance;
    vec3 dp = end - ray.positionTS;
    ivec2 startPixel = ivec2(ray.positionTS.xy * frame.viewport.xy);
    ivec2 endPixel = ivec2(end.xy * frame.viewport.xy);
    ivec2 dp2 = endPixel - startPixel;
    int maxDist = max(abs(dp2.x), abs(dp2.y));
    LinearTrace t;
    t.step = dp / float(max(maxDist, 1));
    t.start = ray.positionTS + t.step;
    t.limit = min(maxDist, maxIterations); // maxDist 0: the ray leaves the screen in this pixel
    return t;
}

// The k-th sample of the ray. Every version computes positions this way (the seed's v0
// accumulates `ray += dp` instead), and `precise` rules out contraction differences, so
// v0, v1 and v2 sample exactly the same texels.
vec3 rayAt(LinearTrace t, int k) {
    precise vec3 r = t.start + t.step * float(k);
    return r;
}

// Background pixels (depth 1: nothing was drawn) are never hit: a ray that reaches the
// far plane there is a miss and gets the fallback (sky) colour. The seed's listing lets
// such rays "hit" the far plane; excluding them makes sky reflections the same in every
// tracer instead of depending on rounding at z = 1.
bool isHit(vec3 rayTS, float depth, float maxThickness) {
    float thickness = rayTS.z - depth;
    return depth < 1.0 && thickness >= 0.0 && thickness < maxThickness;
}

// v0: one sample per iteration, `if (hit) break`.
int traceLinearV0(LinearTrace t, float maxThickness, inout uint samples) {
    for (int i = 0; i < t.limit; i++) {
        samples++;
        vec3 ray = rayAt(t, i);
        if (isHit(ray, depthAt(ray.xy), maxThickness))
            return i;
    }
    return -1;
}

// The batched versions run whole batches of four, which lie inside the limit and need
// no per-sample limit test, then at most one partial batch whose samples past the limit
// are masked. Same samples, same order, same result as v0.

// v1: four samples per iteration (batched texture fetches), then four branches.
int traceLinearV1(LinearTrace t, float maxThickness, inout uint samples) {
    int i = 0;
    for (; i + 4 <= t.limit; i += 4) {
        samples += 4u;
        vec3 r0 = rayAt(t, i), r1 = rayAt(t, i + 1), r2 = rayAt(t, i + 2), r3 = rayAt(t, i + 3);
        float d3 = depthAt(r3.xy);
        float d2 = depthAt(r2.xy);
        float d1 = depthAt(r1.xy);
        float d0 = depthAt(r0.xy);
        if (isHit(r0, d0, maxThickness))
            return i;
        if (isHit(r1, d1, maxThickness))
            return i + 1;
        if (isHit(r2, d2, maxThickness))
            return i + 2;
        if (isHit(r3, d3, maxThickness))
            return i + 3;
    }
    if (i < t.limit) { // the last, partial batch
        samples += 4u;
        vec3 r0 = rayAt(t, i), r1 = rayAt(t, i + 1), r2 = rayAt(t, i + 2), r3 = rayAt(t, i + 3);
        float d3 = depthAt(r3.xy);
        float d2 = depthAt(r2.xy);
        float d1 = depthAt(r1.xy);
        float d0 = depthAt(r0.xy);
        if (isHit(r0, d0, maxThickness))
            return i;
        if (i + 1 < t.limit && isHit(r1, d1, maxThickness))
            return i + 1;
        if (i + 2 < t.limit && isHit(r2, d2, maxThickness))
            return i + 2;
        if (i + 3 < t.limit && isHit(r3, d3, maxThickness))
            return i + 3;
    }
    return -1;
}

// v2: four samples per iteration, hits chosen by conditional assignment in the order
// 3, 2, 1, 0 so the nearest wins; one branch per batch.
int traceLinearV2(LinearTrace t, float maxThickness, inout uint samples) {
    int hitIndex = -1;
    int i = 0;
    for (; i + 4 <= t.limit; i += 4) {
        samples += 4u;
        vec3 r0 = rayAt(t, i), r1 = rayAt(t, i + 1), r2 = rayAt(t, i + 2), r3 = rayAt(t, i + 3);
        float d3 = depthAt(r3.xy);
        float d2 = depthAt(r2.xy);
        float d1 = depthAt(r1.xy);
        float d0 = depthAt(r0.xy);
        float t3 = r3.z - d3, t2 = r2.z - d2, t1 = r1.z - d1, t0 = r0.z - d0;
        hitIndex = (d3 < 1.0 && t3 >= 0.0 && t3 < maxThickness) ? i + 3 : hitIndex;
        hitIndex = (d2 < 1.0 && t2 >= 0.0 && t2 < maxThickness) ? i + 2 : hitIndex;
        hitIndex = (d1 < 1.0 && t1 >= 0.0 && t1 < maxThickness) ? i + 1 : hitIndex;
        hitIndex = (d0 < 1.0 && t0 >= 0.0 && t0 < maxThickness) ? i : hitIndex;
        if (hitIndex != -1)
            return hitIndex;
    }
    if (i < t.limit) { // the last, partial batch
        samples += 4u;
        vec3 r0 = rayAt(t, i), r1 = rayAt(t, i + 1), r2 = rayAt(t, i + 2), r3 = rayAt(t, i + 3);
        float d3 = depthAt(r3.xy);
        float d2 = depthAt(r2.xy);
        float d1 = depthAt(r1.xy);
        float d0 = depthAt(r0.xy);
        float t3 = r3.z - d3, t2 = r2.z - d2, t1 = r1.z - d1, t0 = r0.z - d0;
        hitIndex = (i + 3 < t.limit && d3 < 1.0 && t3 >= 0.0 && t3 < maxThickness) ? i + 3 : hitIndex;
        hitIndex = (i + 2 < t.limit && d2 < 1.0 && t2 >= 0.0 && t2 < maxThickness) ? i + 2 : hitIndex;
        hitIndex = (i + 1 < t.limit && d1 < 1.0 && t1 >= 0.0 && t1 < maxThickness) ? i + 1 : hitIndex;
        hitIndex = (d0 < 1.0 && t0 >= 0.0 && t0 < maxThickness) ? i : hitIndex;
    }
    return hitIndex;
}

#endif
