// SSR: the per-pixel set-up of Sugu Lee's linear tracer (the seed), in glint's Vulkan
// conventions. Texture space is [0,1]^2 x [0,1] depth. glint's projection already flips
// y (Vulkan NDC y points down, like pixel rows), so pixel -> clip space needs no y flip
// and clip -> texture space is xy * 0.5 + 0.5 (the seed's Metal code flips y twice).
#ifndef GLINT_SSR_COMMON_GLSL
#define GLINT_SSR_COMMON_GLSL

#include "frame_uniforms.glsl"

layout(set = 0, binding = 2) uniform sampler2D depthTexture;

// Point sampling, as the seed's pointSampler: the texel containing uv (clamped).
ivec2 texelOf(vec2 uv) { return clamp(ivec2(uv * frame.viewport.xy), ivec2(0), ivec2(frame.viewport.xy) - 1); }
float depthAt(vec2 uv) { return texelFetch(depthTexture, texelOf(uv), 0).r; }

struct SsrRay {
    vec3 positionTS;   // texture-space start (pixel centre, sampled depth)
    vec3 directionTS;  // normalized in clip space, then scaled to texture space
    float maxDistance; // along directionTS until the ray leaves [0,1] in x, y or z
};

SsrRay computePositionAndReflection(ivec2 pixel, vec3 normalVS) {
    float sampleDepth = texelFetch(depthTexture, pixel, 0).r;
    vec4 positionCS = vec4((vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0, sampleDepth, 1.0);
    vec4 positionVS = frame.inverseProjection * positionCS;
    positionVS /= positionVS.w;
    vec3 cameraToSample = normalize(positionVS.xyz);
    vec4 reflectionVS = vec4(reflect(cameraToSample, normalVS), 0.0);
    vec4 endVS = positionVS + reflectionVS * 1000.0;
    // An end point behind the camera (z > 0 in glint's right-handed view space) would
    // project wrongly: move it in front, as the seed does (it divides by its z).
    endVS /= (endVS.z > 0.0 ? -endVS.z : 1.0);
    vec4 endCS = frame.projection * vec4(endVS.xyz, 1.0);
    endCS /= endCS.w;
    vec3 directionCS = normalize((endCS - positionCS).xyz);

    SsrRay ray;
    ray.positionTS = vec3(positionCS.xy * 0.5 + 0.5, positionCS.z);
    ray.directionTS = vec3(directionCS.xy * 0.5, directionCS.z);
    vec3 p = ray.positionTS, d = ray.directionTS;
    float dist = d.x >= 0.0 ? (1.0 - p.x) / d.x : -p.x / d.x;
    dist = min(dist, d.y < 0.0 ? -p.y / d.y : (1.0 - p.y) / d.y);
    // Depth exit: the far plane for rays away from the camera (the seed's case), the near
    // plane for rays toward it (traced only by the Hi-Z tracer, on request).
    dist = min(dist, d.z > 0.0 ? (1.0 - p.z) / d.z : d.z < 0.0 ? -p.z / d.z : 1e30);
    ray.maxDistance = dist;
    return ray;
}

#endif
