// The body of the SSR compute shader; ssr*.comp choose its compile-time variant.
#include "ssr_hiz.glsl"
#include "ssr_linear.glsl"

// Workgroup shape: specialization constants 4 and 5 (SsrSettings::workgroupWidth/Height).
layout(local_size_x_id = 4, local_size_y_id = 5) in;


layout(constant_id = 0) const int kTracer = 2;   // 0, 1, 2: linear v0, v1, v2; 3: Hi-Z
layout(constant_id = 1) const int kHiZStartLevel = 2;
layout(constant_id = 2) const int kHiZStopLevel = 0;
layout(constant_id = 3) const bool kTraceTowardCamera = false; // Hi-Z only: trace rays toward the camera backward
// SSR_INSTRUMENTED: also write the hit buffer and step statistics.
// SSR_WRITE_REFLECTION: also write the reflection-only image.
// They are compile-time switches (thin wrapper files) rather than specialization
// constants so that a variant has no bindings it does not use.

layout(set = 0, binding = 1) uniform sampler2D sceneColorTexture;
layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4, rgba16f) uniform writeonly image2D outputImage;
#if SSR_WRITE_REFLECTION
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D reflectionImage;
#endif
#if SSR_INSTRUMENTED
// x, y: hit position (texture space); z: status; w: depth samples taken.
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D hitImage;
layout(set = 0, binding = 7, std430) buffer SsrStatistics {
    uint maxSamples;
    uint tracedPixels;
    uint hitPixels;
    uint totalSamplesLow;
    uint totalSamplesHigh;
} statistics;
#endif

layout(push_constant) uniform SsrParams {
    vec4 fallbackColor;
    int maxIterations;
    float maxThickness;
    float edgeFade; // fraction of the screen over which hits fade out at its border; 0: off
} params;

const float kStatusNotReflective = 0.0;
const float kStatusNotTraced = 1.0; // ray toward the camera
const float kStatusMiss = 2.0;
const float kStatusHit = 3.0;

float edgeFactor(vec2 uv) {
    if (params.edgeFade <= 0.0)
        return 1.0;
    vec2 distanceToEdge = min(uv, 1.0 - uv);
    return clamp(min(distanceToEdge.x, distanceToEdge.y) / params.edgeFade, 0.0, 1.0);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(frame.viewport.xy))))
        return;
    vec4 normalAndMask = texelFetch(normalMaskTexture, pixel, 0);
    vec4 color = texelFetch(sceneColorTexture, pixel, 0);
    if (normalAndMask.w == 0.0) {
        imageStore(outputImage, pixel, color);
#if SSR_WRITE_REFLECTION
        imageStore(reflectionImage, pixel, vec4(0.0));
#endif
#if SSR_INSTRUMENTED
        imageStore(hitImage, pixel, vec4(0.0, 0.0, kStatusNotReflective, 0.0));
#endif
        return;
    }
    vec3 normalVS = (frame.view * vec4(normalize(normalAndMask.xyz), 0.0)).xyz;
    SsrRay ray = computePositionAndReflection(pixel, normalVS);

    vec4 reflection = params.fallbackColor;
    float status = kStatusNotTraced;
    vec2 hitUv = vec2(0.0);
    uint samples = 0u;
    bool traced = ray.directionTS.z > 0.0 || (kTracer == 3 && kTraceTowardCamera && ray.directionTS.z < 0.0);
    if (traced) { // by default only rays moving away from the camera, as in the seed
        bool found = false;
        vec3 hit = vec3(0.0);
        if (kTracer == 3) {
            found = traceHiZ(ray, params.maxIterations, params.maxThickness, kHiZStartLevel, kHiZStopLevel, hit,
                             samples);
        } else {
            LinearTrace trace = setUpLinearTrace(ray, params.maxIterations);
            int hitIndex = kTracer == 0 ? traceLinearV0(trace, params.maxThickness, samples)
                         : kTracer == 1 ? traceLinearV1(trace, params.maxThickness, samples)
                                        : traceLinearV2(trace, params.maxThickness, samples);
            found = hitIndex >= 0;
            if (found)
                hit = rayAt(trace, hitIndex);
        }
        status = kStatusMiss;
        if (found) {
            hitUv = hit.xy;
            status = kStatusHit;
            reflection = mix(params.fallbackColor, texelFetch(sceneColorTexture, texelOf(hit.xy), 0),
                             edgeFactor(hit.xy));
        }
    }
    imageStore(outputImage, pixel, color + reflection);
#if SSR_WRITE_REFLECTION
    imageStore(reflectionImage, pixel, reflection);
#endif
#if SSR_INSTRUMENTED
    {
        imageStore(hitImage, pixel, vec4(hitUv, status, float(samples)));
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
