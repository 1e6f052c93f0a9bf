// The article's linear tracer, in its three loop versions. All three take the same samples
// in the same order and stop at the same limit, so they return the same hit: v1 and v2
// mask the up-to-three samples of the last batch that lie past the limit (the article's
// listing lets them through, which would make the versions differ).
#ifndef GLINT_SSR_LINEAR_GLSL
#define GLINT_SSR_LINEAR_GLSL

#include "ssr_common.glsl"
#include "ssr_depth_plane.glsl"
#include "ssr_occupancy.glsl"

// Specialization constant 10 (SsrSettings::linearBatch): samples per batch of v1 and v2,
// 4 (the article) or 2 (fewer live registers: two positions and depths, not four).
layout(constant_id = 10) const int kLinearBatch = 4;

struct LinearTrace {
    vec3 start; // first sample: one step out (no self-intersection)
    vec3 step;  // one pixel along the major axis
    int limit;  // samples to take: to the screen border, at most maxIterations
};

// `skip`: samples not taken at the start (the minimum advance, beyond the article's one step).
LinearTrace setUpLinearTrace(SsrRay ray, int maxIterations, int skip) {
    vec3 end = ray.positionTS + ray.directionTS * ray.maxDistance;
    vec3 dp = end - ray.positionTS;
    ivec2 startPixel = ivec2(ray.positionTS.xy * frame.viewport.xy);
    ivec2 endPixel = ivec2(end.xy * frame.viewport.xy);
    ivec2 dp2 = endPixel - startPixel;
    int maxDist = max(abs(dp2.x), abs(dp2.y));
    LinearTrace t;
    t.step = dp / float(max(maxDist, 1));
    skip = min(skip, maxDist);
    t.start = ray.positionTS + t.step * float(1 + skip);
    t.limit = min(maxDist - skip, maxIterations); // 0: the ray leaves the screen in this pixel
    return t;
}

// The k-th sample of the ray. Every version computes positions this way (the article's v0
// accumulates `ray += dp` instead), and `precise` rules out contraction differences, so
// v0, v1 and v2 sample exactly the same texels.
vec3 rayAt(LinearTrace t, int k) {
    precise vec3 r = t.start + t.step * float(k);
    return r;
}

// Background pixels (depth 1: nothing was drawn) are never hit: a ray that reaches the
// far plane there is a miss and gets the fallback (sky) colour. The article's listing lets
// such rays "hit" the far plane; excluding them makes sky reflections the same in every
// tracer instead of depending on rounding at z = 1.
bool isHit(vec3 rayTS, float depth, HitWindow window) {
    return depth < 1.0 && rayTS.z >= depth && !beyondThickness(rayTS.z, depth, window);
}

// Specialization constant 12 (SsrSettings::crossingTest): also test where the ray leaves
// the previous sample's texel (halfway to this sample) against that texel's depth. A
// surface only one pixel tall along the ray (the top edge of a step seen past it) can
// otherwise lie between two samples: in front of it at one, in front of the next surface
// at the other. The depth is the one already fetched, so it costs no sample.
layout(constant_id = 12) const bool kCrossingTest = true;

// What sample i found: nothing, a hit at the sample (the crossing since sample i - 1,
// whose position and depth are given, then the sample itself), or a hit on the depth
// plane of sample i - 1's texel (ssr_depth_plane.glsl). Sample 0 has no previous one
// (hasPrevious false).
const int kNoHit = 0;
const int kSampleHit = 1;
const int kPlaneHit = 2;

// The plane test's candidate: the ray was in front of sample i - 1's surface and is now
// far behind sample i's (it passed behind it) or over the background.
bool planeCandidate(vec3 previousRay, float previousDepth, vec3 ray, float depth, HitWindow window) {
    return previousDepth < 1.0 && previousRay.z < previousDepth &&
           (depth >= 1.0 || (ray.z > depth && beyondThickness(ray.z, depth, window)));
}

// The one texel-long stretch of the ray inside sample i - 1's texel (along the major axis).
vec3 texelEntry(vec3 previousRay, vec3 ray) {
    return previousRay - 0.5 * (ray - previousRay);
}

int sampleHits(vec3 previousRay, float previousDepth, bool hasPrevious, vec3 ray, float depth,
               HitWindow window) {
    if (kCrossingTest && hasPrevious && isHit(0.5 * (previousRay + ray), previousDepth, window))
        return kSampleHit;
    if (isHit(ray, depth, window))
        return kSampleHit;
    vec3 crossing;
    if (kDepthPlaneTest && hasPrevious && planeCandidate(previousRay, previousDepth, ray, depth, window) &&
        crossesTexelPlane(texelEntry(previousRay, ray), 0.5 * (previousRay + ray), texelOf(previousRay.xy),
                          previousDepth, crossing))
        return kPlaneHit;
    return kNoHit;
}

// A trace's result: -1 (no hit) or the hit's sample index, plus kPlaneHitBit for a hit
// on the depth plane of the sample before it.
const int kPlaneHitBit = 1 << 24;
int hitResult(int index, int kind) {
    return kind == kNoHit ? -1 : kind == kPlaneHit ? index | kPlaneHitBit : index;
}

// The hit lies between sample k - 1 (in front of the surface) and sample k (behind it,
// within the window): bisect that pixel-long segment for where the ray goes behind the
// surface, so the hit is no longer up to a whole step past the true intersection. Done
// once after the loop, the same for every loop version.
vec3 refineHit(LinearTrace t, int k) {
    vec3 behind = rayAt(t, k);
    vec3 before = behind - t.step;
    for (int i = 0; i < 4; ++i) {
        vec3 middle = 0.5 * (before + behind);
        float depth = depthAt(middle.xy);
        if (depth < 1.0 && middle.z >= depth)
            behind = middle;
        else
            before = middle;
    }
    return behind;
}

// The point a trace result stands for: on a plane hit the crossing inside sample k - 1's
// texel (recomputed here, once per ray, from the same values the loop used); otherwise
// sample k, bisected when `refine`.
vec3 linearHitPoint(LinearTrace t, int result, bool refine) {
    int k = result & (kPlaneHitBit - 1);
    if ((result & kPlaneHitBit) == 0)
        return refine ? refineHit(t, k) : rayAt(t, k);
    vec3 previousRay = rayAt(t, k - 1);
    vec3 ray = rayAt(t, k);
    vec3 crossing;
    crossesTexelPlane(texelEntry(previousRay, ray), 0.5 * (previousRay + ray), texelOf(previousRay.xy),
                      depthAt(previousRay.xy), crossing);
    return crossing;
}

// v0: one sample per iteration, `if (hit) break`.
int traceLinearV0(LinearTrace t, HitWindow window, inout uint samples) {
    vec3 previousRay = vec3(0.0);
    float previousDepth = 1.0;
    for (int i = 0; i < t.limit; i++) {
        if (occupancyTooLow())
            return -1;
        samples++;
        vec3 ray = rayAt(t, i);
        float depth = depthAt(ray.xy);
        int kind = sampleHits(previousRay, previousDepth, i > 0, ray, depth, window);
        if (kind != kNoHit)
            return hitResult(i, kind);
        previousRay = ray;
        previousDepth = depth;
    }
    return -1;
}

// The batched versions run whole batches of four, which lie inside the limit, then at
// most one partial batch whose samples past the limit are masked. Same samples, same
// order, same result as v0. The helpers take `valid`, the samples of the batch inside
// the limit: whole batches pass the literal 4, so the limit tests fold away.

struct Batch {
    vec3 r0, r1, r2, r3; // sample positions i .. i+3
    float d0, d1, d2, d3;
    vec3 rp;  // sample i - 1 (for the crossing test)
    float dp; // its depth (the last batch's d3; unused for i = 0)
};

// Four positions, then four fetches issued back to back (the article fetches 3, 2, 1, 0).
Batch fetchBatch(LinearTrace t, int i, float previousDepth) {
    Batch b;
    b.rp = rayAt(t, i - 1);
    b.dp = previousDepth;
    b.r0 = rayAt(t, i);
    b.r1 = rayAt(t, i + 1);
    b.r2 = rayAt(t, i + 2);
    b.r3 = rayAt(t, i + 3);
    b.d3 = depthAt(b.r3.xy);
    b.d2 = depthAt(b.r2.xy);
    b.d1 = depthAt(b.r1.xy);
    b.d0 = depthAt(b.r0.xy);
    return b;
}

// The batch of two: the same samples, two at a time.
struct Batch2 {
    vec3 r0, r1;
    float d0, d1;
    vec3 rp;
    float dp;
};

Batch2 fetchBatch2(LinearTrace t, int i, float previousDepth) {
    Batch2 b;
    b.rp = rayAt(t, i - 1);
    b.dp = previousDepth;
    b.r0 = rayAt(t, i);
    b.r1 = rayAt(t, i + 1);
    b.d1 = depthAt(b.r1.xy);
    b.d0 = depthAt(b.r0.xy);
    return b;
}

int firstHitBranching2(Batch2 b, int i, int valid, HitWindow window) {
    int kind = sampleHits(b.rp, b.dp, i > 0, b.r0, b.d0, window);
    if (kind != kNoHit)
        return hitResult(i, kind);
    kind = 1 < valid ? sampleHits(b.r0, b.d0, true, b.r1, b.d1, window) : kNoHit;
    return hitResult(i + 1, kind);
}

int firstHitSelecting2(Batch2 b, int i, int valid, HitWindow window) {
    int kind = 1 < valid ? sampleHits(b.r0, b.d0, true, b.r1, b.d1, window) : kNoHit;
    int hitIndex = hitResult(i + 1, kind);
    kind = sampleHits(b.rp, b.dp, i > 0, b.r0, b.d0, window);
    return kind != kNoHit ? hitResult(i, kind) : hitIndex;
}

// v1's test: four branches, the nearest first.
int firstHitBranching(Batch b, int i, int valid, HitWindow window) {
    int kind = sampleHits(b.rp, b.dp, i > 0, b.r0, b.d0, window);
    if (kind != kNoHit)
        return hitResult(i, kind);
    kind = 1 < valid ? sampleHits(b.r0, b.d0, true, b.r1, b.d1, window) : kNoHit;
    if (kind != kNoHit)
        return hitResult(i + 1, kind);
    kind = 2 < valid ? sampleHits(b.r1, b.d1, true, b.r2, b.d2, window) : kNoHit;
    if (kind != kNoHit)
        return hitResult(i + 2, kind);
    kind = 3 < valid ? sampleHits(b.r2, b.d2, true, b.r3, b.d3, window) : kNoHit;
    return hitResult(i + 3, kind);
}

// v2's test: conditional assignment in the order 3, 2, 1, 0 so the nearest wins.
int firstHitSelecting(Batch b, int i, int valid, HitWindow window) {
    int hitIndex = -1;
    int kind = 3 < valid ? sampleHits(b.r2, b.d2, true, b.r3, b.d3, window) : kNoHit;
    hitIndex = kind != kNoHit ? hitResult(i + 3, kind) : hitIndex;
    kind = 2 < valid ? sampleHits(b.r1, b.d1, true, b.r2, b.d2, window) : kNoHit;
    hitIndex = kind != kNoHit ? hitResult(i + 2, kind) : hitIndex;
    kind = 1 < valid ? sampleHits(b.r0, b.d0, true, b.r1, b.d1, window) : kNoHit;
    hitIndex = kind != kNoHit ? hitResult(i + 1, kind) : hitIndex;
    kind = sampleHits(b.rp, b.dp, i > 0, b.r0, b.d0, window);
    hitIndex = kind != kNoHit ? hitResult(i, kind) : hitIndex;
    return hitIndex;
}

// v1: four (or two) samples per iteration (batched texture fetches), then one branch per
// sample.
int traceLinearV1(LinearTrace t, HitWindow window, inout uint samples) {
    int i = 0;
    float previousDepth = 1.0; // none before sample 0
    if (kLinearBatch == 2) {
        for (; i + 2 <= t.limit; i += 2) {
            if (occupancyTooLow())
                return -1;
            samples += 2u;
            Batch2 b = fetchBatch2(t, i, previousDepth);
            int hit = firstHitBranching2(b, i, 2, window);
            if (hit != -1)
                return hit;
            previousDepth = b.d1;
        }
        if (i < t.limit) { // the last, single sample
            samples += 2u;
            return firstHitBranching2(fetchBatch2(t, i, previousDepth), i, t.limit - i, window);
        }
        return -1;
    }
    for (; i + 4 <= t.limit; i += 4) {
        if (occupancyTooLow())
            return -1;
        samples += 4u;
        Batch b = fetchBatch(t, i, previousDepth);
        int hit = firstHitBranching(b, i, 4, window);
        if (hit != -1)
            return hit;
        previousDepth = b.d3;
    }
    if (i < t.limit) { // the last, partial batch
        samples += 4u;
        return firstHitBranching(fetchBatch(t, i, previousDepth), i, t.limit - i, window);
    }
    return -1;
}

// v2: four (or two) samples per iteration, hits chosen by conditional assignment; one
// branch per batch.
int traceLinearV2(LinearTrace t, HitWindow window, inout uint samples) {
    int i = 0;
    float previousDepth = 1.0; // none before sample 0
    if (kLinearBatch == 2) {
        for (; i + 2 <= t.limit; i += 2) {
            if (occupancyTooLow())
                return -1;
            samples += 2u;
            Batch2 b = fetchBatch2(t, i, previousDepth);
            int hit = firstHitSelecting2(b, i, 2, window);
            if (hit != -1)
                return hit;
            previousDepth = b.d1;
        }
        if (i < t.limit) { // the last, single sample
            samples += 2u;
            return firstHitSelecting2(fetchBatch2(t, i, previousDepth), i, t.limit - i, window);
        }
        return -1;
    }
    for (; i + 4 <= t.limit; i += 4) {
        if (occupancyTooLow())
            return -1;
        samples += 4u;
        Batch b = fetchBatch(t, i, previousDepth);
        int hit = firstHitSelecting(b, i, 4, window);
        if (hit != -1)
            return hit;
        previousDepth = b.d3;
    }
    if (i < t.limit) { // the last, partial batch
        samples += 4u;
        return firstHitSelecting(fetchBatch(t, i, previousDepth), i, t.limit - i, window);
    }
    return -1;
}

#endif
