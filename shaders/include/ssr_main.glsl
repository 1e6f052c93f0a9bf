// The body of the SSR compute shader; ssr*.comp choose its compile-time variant.
// Output: the reflection image, rgb = the colour the reflected ray finds (the scene
// colour at the hit, the pre-filtered environment on a miss), a = confidence (hit,
// times the screen-edge, distance and toward-camera fades). ssr_composite.comp turns it
// into the final colour.
#define GLINT_ENVIRONMENT_BINDING                                                                            \
    10 // 10, 11, 12: the environment map, for the miss colour (environment.glsl)
#include "environment.glsl"
#include "ssr_glossy_sample.glsl"
#include "ssr_hiz.glsl"
#include "ssr_linear.glsl"
#include "ssr_tiles.glsl"

// Workgroup shape: specialization constants 4 and 5 (SsrSettings::workgroupWidth/Height).
layout(local_size_x_id = 4, local_size_y_id = 5) in;

layout(constant_id = 0) const int kTracer = 2; // 0, 1, 2: linear v0, v1, v2; 3: Hi-Z
layout(constant_id = 1) const int kHiZStartLevel = 2;
layout(constant_id = 2) const int kHiZStopLevel = 0;
const bool kTraceTowardCamera = kTowardCameraEnd; // constant 3: both tracers; Hi-Z traces such rays backward
layout(constant_id = 7) const bool kRejectBackFaces = true;
layout(constant_id = 8) const bool kRefineHits = true; // linear tracers: bisect the last step
// SsrSettings::glossy: pixels rougher than params.mirrorRoughness reflect about a GGX-sampled
// normal (ssr_glossy_sample.glsl); off, and at or below it, the exact mirror ray.
layout(constant_id = 13) const bool kGlossy = false;
// Constant 11 (SsrSettings::halfResolution): one ray per 2x2 quad (quadRepresentative),
// written to a half-size image that ssr_upsample.comp brings to full resolution.
layout(constant_id = 11) const bool kHalfResolution = false;
// SSR_TILED (SsrSettings::classifyTiles): the dispatch runs one workgroup per listed tile
// (ssr_classify_tiles.comp wrote the list and the other tiles' output). A compile-time
// switch like SSR_INSTRUMENTED: the full-screen variant has no tile-list binding.
#ifndef SSR_TILED
#define SSR_TILED 0
#endif
// SSR_INSTRUMENTED: also write the hit buffer and step statistics. A compile-time
// switch (thin wrapper files) rather than a specialization constant so that a variant
// has no bindings it does not use. SSR_HIT_BUFFER alone (ssr_hits.comp): the hit buffer
// without the statistics' atomics, for what reads the hits (the glossy chain's hit
// reprojection).
#ifndef SSR_HIT_BUFFER
#define SSR_HIT_BUFFER SSR_INSTRUMENTED
#endif

layout(set = 0, binding = 1) uniform sampler2D sceneColorTexture;
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D reflectionImage;
#if SSR_TILED
// The tiles to trace, x | y << 16 in tile units (ssr_classify_tiles.comp).
layout(set = 0, binding = 9, std430) readonly buffer SsrTileList {
    uint tiles[];
}
tileList;
#endif
#if SSR_HIT_BUFFER
// x, y: hit position (texture space); z: status; w: depth samples taken.
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D hitImage;
#endif
#if SSR_INSTRUMENTED
layout(set = 0, binding = 7, std430) buffer SsrStatistics {
    uint maxSamples;
    uint tracedPixels;
    uint hitPixels;
    uint totalSamplesLow;
    uint totalSamplesHigh;
}
statistics;
#endif

layout(push_constant) uniform SsrParams {
    int maxIterations;
    float maxThickness;
    float minAdvance;       // pixels: hits nearer the start are self-hits
    float maxRoughness;     // rougher surfaces are not traced
    float edgeFade;         // fraction of the screen over which hits fade at its border; 0: off
    float maxDistance;      // view-space units from the start at which hits have faded out
    float distanceFade;     // fraction of maxDistance over which they fade; 0: off
    float towardCameraFade; // view-space z of the reflection direction at which hits have faded out; 0: off
    float mirrorRoughness;  // glossy rays only above this roughness
    uint frameIndex;        // picks the frame's glossy samples
}
params;

const float kStatusNotReflective = 0.0;
const float kStatusNotTraced = 1.0; // ray toward the camera with tracing toward it off
const float kStatusMiss = 2.0;
const float kStatusHit = 3.0;

float edgeFactor(vec2 uv) {
    if (params.edgeFade <= 0.0)
        return 1.0;
    vec2 distanceToEdge = min(uv, 1.0 - uv);
    return clamp(min(distanceToEdge.x, distanceToEdge.y) / params.edgeFade, 0.0, 1.0);
}

float distanceFactor(vec3 startVS, vec3 hitTS) {
    if (params.distanceFade <= 0.0)
        return 1.0;
    vec4 hitVS = frame.inverseProjection * vec4(hitTS.xy * 2.0 - 1.0, depthAt(hitTS.xy), 1.0);
    float d = length(hitVS.xyz / hitVS.w - startVS);
    return clamp((params.maxDistance - d) / (params.distanceFade * params.maxDistance), 0.0, 1.0);
}

float towardCameraFactor(vec3 directionVS) {
    if (params.towardCameraFade <= 0.0)
        return 1.0;
    return 1.0 - smoothstep(0.0, params.towardCameraFade, directionVS.z);
}

const int kMaxTraces = 4; // the first trace and up to three continuations past rejected hits

// One trace with the chosen tracer; true on a hit, at `hit` (texture space).
bool traceFrom(SsrRay ray, HitWindow window, out vec3 hit, inout uint samples) {
    hit = vec3(0.0);
    if (kTracer == 3)
        return traceHiZ(ray, params.maxIterations, window, kHiZStartLevel, kHiZStopLevel, hit, samples);
    // The linear tracer's first sample is one pixel out: skip the rest of the minimum
    // advance instead of stopping at a self-hit there.
    LinearTrace trace = setUpLinearTrace(ray, params.maxIterations, max(int(ceil(params.minAdvance)) - 1, 0));
    int hitIndex = kTracer == 0   ? traceLinearV0(trace, window, samples)
                   : kTracer == 1 ? traceLinearV1(trace, window, samples)
                                  : traceLinearV2(trace, window, samples);
    if (hitIndex >= 0)
        hit = linearHitPoint(trace, hitIndex, kRefineHits);
    return hitIndex >= 0;
}

// The guards against wrong hits: a surface seen from behind (its normal faces the way
// the ray goes) and hits within the minimum advance of the start (self-hits).
bool acceptedHit(SsrRay ray, vec3 hit) {
    if (length((hit.xy - ray.positionTS.xy) * frame.viewport.xy) < params.minAdvance)
        return false;
    if (!kRejectBackFaces)
        return true;
    vec3 normal = texelFetch(normalMaskTexture, texelOf(hit.xy), 0).xyz;
    vec3 normalVS = (frame.view * vec4(normalize(normal), 0.0)).xyz;
    return dot(normalVS, ray.directionVS) < 0.0;
}

// The pixel this invocation shades: its place in the listed tile, or in the full-screen grid.
ivec2 shadedPixel() {
#if SSR_TILED
    uint tile = tileList.tiles[gl_WorkGroupID.x];
    return ivec2(tile & 0xffffu, tile >> 16) * ivec2(gl_WorkGroupSize.xy) + ivec2(gl_LocalInvocationID.xy);
#else
    return ivec2(gl_GlobalInvocationID.xy);
#endif
}

void main() {
    // `texel`: where the result goes (the half-size image at half resolution); `pixel`:
    // the full-resolution pixel whose ray is traced.
    ivec2 texel = shadedPixel();
    ivec2 screen = ivec2(frame.viewport.xy);
    if (any(greaterThanEqual(texel, kHalfResolution ? (screen + 1) / 2 : screen)))
        return;
    ivec2 pixel =
        kHalfResolution ? quadRepresentative(normalMaskTexture, texel, screen, params.maxRoughness) : texel;
    vec4 normalAndSmoothness = texelFetch(normalMaskTexture, pixel, 0);
    float roughness = 1.0 - normalAndSmoothness.w;
    if (!ssrTraces(normalAndSmoothness, params.maxRoughness)) {
        imageStore(reflectionImage, texel, vec4(0.0));
#if SSR_HIT_BUFFER
        imageStore(hitImage, texel, vec4(0.0, 0.0, kStatusNotReflective, 0.0));
#endif
        return;
    }
    vec3 normalVS = (frame.view * vec4(normalize(normalAndSmoothness.xyz), 0.0)).xyz;
    if (kGlossy && roughness > params.mirrorRoughness)
        normalVS = glossyReflectionNormal(pixel, normalVS, roughness, params.frameIndex);
    SsrRay ray = computePositionAndReflection(pixel, normalVS);
    vec3 directionWS = (transpose(frame.view) * vec4(ray.directionVS, 0.0)).xyz;

    vec3 reflection = environmentSpecular(directionWS, clamp(roughness, 0.04, 1.0));
    float confidence = 0.0;
    float status = kStatusNotTraced;
    vec2 hitUv = vec2(0.0);
    uint samples = 0u;
    bool traced = ray.directionTS.z > 0.0 || (kTraceTowardCamera && ray.directionTS.z < 0.0);
    if (traced) {
        beginOccupancyCount();
        status = kStatusMiss;
        HitWindow window = HitWindow(params.maxThickness, ray.depthStep);
        // A rejected hit (back face, self-hit) is not the end of the ray: trace on from
        // just past it, a few times at most (rejections are rare; each costs a trace).
        SsrRay current = ray;
        for (int attempt = 0; attempt < kMaxTraces; ++attempt) {
            vec3 hit;
            if (!traceFrom(current, window, hit, samples))
                break;
            if (acceptedHit(ray, hit)) {
                hitUv = hit.xy;
                status = kStatusHit;
                reflection = texelFetch(sceneColorTexture, texelOf(hit.xy), 0).rgb;
                confidence = edgeFactor(hit.xy) * distanceFactor(ray.positionVS, hit) *
                             towardCameraFactor(ray.directionVS);
                break;
            }
            float travelled = dot(hit - current.positionTS, current.directionTS) /
                              dot(current.directionTS, current.directionTS);
            current.positionTS = hit;
            current.maxDistance -= travelled;
            if (current.maxDistance <= 0.0)
                break;
        }
    }
    imageStore(reflectionImage, texel, vec4(reflection, confidence));
#if SSR_HIT_BUFFER
    imageStore(hitImage, texel, vec4(hitUv, status, float(samples)));
#endif
#if SSR_INSTRUMENTED
    {
        atomicMax(statistics.maxSamples, samples);
        if (status != kStatusNotTraced)
            atomicAdd(statistics.tracedPixels, 1u);
        if (status == kStatusHit)
            atomicAdd(statistics.hitPixels, 1u);
        uint before = atomicAdd(statistics.totalSamplesLow, samples);
        if (before + samples < before) // carry into the high word
            atomicAdd(statistics.totalSamplesHigh, 1u);
    }
#endif
}
