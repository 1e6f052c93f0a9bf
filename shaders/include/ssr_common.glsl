// SSR: the per-pixel set-up of Sugu Lee's linear tracer (the article), in glint's Vulkan
// conventions. Texture space is [0,1]^2 x [0,1] depth. glint's projection already flips
// y (Vulkan NDC y points down, like pixel rows), so pixel -> clip space needs no y flip
// and clip -> texture space is xy * 0.5 + 0.5 (the article's Metal code flips y twice).
#ifndef GLINT_SSR_COMMON_GLSL
#define GLINT_SSR_COMMON_GLSL

#include "frame_uniforms.glsl"

layout(set = 0, binding = 2) uniform sampler2D depthTexture;

// Point sampling, as the article's pointSampler: the texel containing uv (clamped).
ivec2 texelOf(vec2 uv) {
    return clamp(ivec2(uv * frame.viewport.xy), ivec2(0), ivec2(frame.viewport.xy) - 1);
}
float depthAt(vec2 uv) {
    return texelFetch(depthTexture, texelOf(uv), 0).r;
}

// Thickness models (specialization constant 6, SsrThickness): 0 = the article's window in
// clip-space depth; 1 = a window in view-space units that grows linearly with distance
// beyond one unit (a pixel's footprint grows that way, and the ray advances about a
// pixel per step, so a fixed world-space window would let far rays step through
// surfaces while a clip-space one grows with distance squared and swallows silhouettes).
layout(constant_id = 6) const int kThicknessMode = 1;
// Specialization constant 3 (SsrSettings::traceTowardCamera): rays toward the camera are
// traced, so their end point must lie on the ray.
layout(constant_id = 3) const bool kTowardCameraEnd = true;

// Distance from the camera plane (positive) of a clip-space depth.
float viewDistance(float depth) {
    return -(frame.inverseProjection[2].z * depth + frame.inverseProjection[3].z) /
           (frame.inverseProjection[2].w * depth + frame.inverseProjection[3].w);
}

// The acceptance window of a hit: the thickness setting, and how far in depth the ray
// moves per pixel along its major axis (texture-space depth, signed).
struct HitWindow {
    float maxThickness;
    float depthStep;
};

// True when the ray, behind the surface, is farther behind it than the thickness window:
// it passes behind the object rather than into it. In view space the window is at least
// the depth the ray covers in one pixel, so a ray steep in depth cannot step over a
// surface between two samples (at any resolution).
bool beyondThickness(float rayDepth, float surfaceDepth, HitWindow window) {
    if (kThicknessMode == 0)
        return rayDepth - surfaceDepth >= window.maxThickness;
    float surface = viewDistance(surfaceDepth);
    float ray = viewDistance(rayDepth);
    float previous = viewDistance(clamp(rayDepth - window.depthStep, 0.0, 0.9999999));
    return ray - surface >= max(window.maxThickness * max(surface, 1.0), abs(ray - previous));
}

struct SsrRay {
    vec3 positionTS;   // texture-space start (pixel centre, sampled depth)
    vec3 directionTS;  // normalized in clip space, then scaled to texture space
    float maxDistance; // along directionTS until the ray leaves [0,1] in x, y or z
    vec3 positionVS;   // view-space start
    vec3 directionVS;  // view-space reflection direction (normalized); +z points toward the camera
    float depthStep;   // texture-space depth change per pixel along the major axis
};

SsrRay computePositionAndReflection(ivec2 pixel, vec3 normalVS) {
    float sampleDepth = texelFetch(depthTexture, pixel, 0).r;
    vec4 positionCS = vec4((vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0, sampleDepth, 1.0);
    vec4 positionVS = frame.inverseProjection * positionCS;
    positionVS /= positionVS.w;
    vec3 cameraToSample = normalize(positionVS.xyz);
    vec4 reflectionVS = vec4(reflect(cameraToSample, normalVS), 0.0);
    vec4 endVS = positionVS + reflectionVS * 1000.0;
    if (kTowardCameraEnd && endVS.z > -viewDistance(0.0)) {
        // A ray toward the camera ends where it meets the near plane (just in front of
        // it), so the end point lies on the ray and projects correctly.
        float toNear = (-viewDistance(0.0) * 1.001 - positionVS.z) / reflectionVS.z;
        endVS = positionVS + reflectionVS * max(toNear, 0.0);
    } else {
        // An end point behind the camera (z > 0 in glint's right-handed view space) would
        // project wrongly: move it in front, as the article does (it divides by its z; only
        // rays away from the camera are traced then, whose end is never behind it).
        endVS /= (endVS.z > 0.0 ? -endVS.z : 1.0);
    }
    vec4 endCS = frame.projection * vec4(endVS.xyz, 1.0);
    endCS /= endCS.w;
    vec3 directionCS = normalize((endCS - positionCS).xyz);

    SsrRay ray;
    ray.positionVS = positionVS.xyz;
    ray.directionVS = reflectionVS.xyz;
    ray.positionTS = vec3(positionCS.xy * 0.5 + 0.5, positionCS.z);
    ray.directionTS = vec3(directionCS.xy * 0.5, directionCS.z);
    vec3 p = ray.positionTS, d = ray.directionTS;
    float dist = d.x >= 0.0 ? (1.0 - p.x) / d.x : -p.x / d.x;
    dist = min(dist, d.y < 0.0 ? -p.y / d.y : (1.0 - p.y) / d.y);
    // Depth exit: the far plane for rays away from the camera (the article's case), the near
    // plane for rays toward it (traced only by the Hi-Z tracer, on request).
    dist = min(dist, d.z > 0.0 ? (1.0 - p.z) / d.z : d.z < 0.0 ? -p.z / d.z : 1e30);
    ray.maxDistance = dist;
    ray.depthStep = d.z / max(max(abs(d.x) * frame.viewport.x, abs(d.y) * frame.viewport.y), 1e-12);
    return ray;
}

#endif
