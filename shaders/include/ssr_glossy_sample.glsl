// SSR glossy rays: the microfacet normal a rough pixel reflects its view ray about,
// sampled from GGX's distribution of visible normals (Heitz, "Sampling the GGX
// Distribution of Visible Normals", JCGT 2018). Reflecting the view ray about the sampled
// normal instead of the surface normal gives a ray distributed as the specular lobe, so
// the tracers stay unchanged: ssr_main.glsl hands this normal to
// computePositionAndReflection. Averaged over frames and neighbours (ssr_temporal.comp,
// ssr_denoise.comp) the rays converge to the lobe's reflection; no PDF weight is needed
// because the composite applies the split-sum BRDF weight to the average.
//
// The random numbers are a per-frame low-discrepancy sequence generated in code: the R2
// sequence (Roberts 2018, additive recurrence on the plastic number) over frames, offset
// per pixel by R2's dither mask (blue-noise-like across the screen) and a hash, so
// neighbouring pixels take different samples of the lobe in the same frame and each
// pixel walks an evenly spread sequence over time.
#ifndef GLINT_SSR_GLOSSY_SAMPLE_GLSL
#define GLINT_SSR_GLOSSY_SAMPLE_GLSL

#include "ssr_common.glsl"

// The plastic number's reciprocal powers in 0.32 fixed point: integer wrap-around is the
// fractional part, exactly, for any frame index (floats lose it after a few thousand).
const uint kR2A1 = 3242174889u; // 1 / 1.3247179572...
const uint kR2A2 = 2447445414u; // 1 / 1.3247179572...^2

uint glossyHash(uvec2 p) { // PCG-style 2D hash (Jarzynski & Olano, JCGT 2020)
    uvec3 v = uvec3(p, p.x ^ p.y) * 1664525u + 1013904223u;
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v ^= v >> 16u;
    return v.x + v.y * v.z;
}

// Two numbers in [0, 1) for this pixel and frame.
vec2 glossyRandom(ivec2 pixel, uint frameIndex) {
    uvec2 p = uvec2(pixel);
    uint dither = p.x * kR2A1 + p.y * kR2A2; // R2 dither mask
    uvec2 offset = uvec2(dither, glossyHash(p));
    uvec2 bits = uvec2(frameIndex * kR2A1, frameIndex * kR2A2) + offset;
    return vec2(bits >> 8u) * (1.0 / 16777216.0);
}

// Heitz 2018, listing 1: a visible normal for view direction v (tangent space, z = the
// surface normal) and GGX width alpha.
vec3 sampleGgxVisibleNormal(vec3 v, float alpha, vec2 u) {
    vec3 vh = normalize(vec3(alpha * v.x, alpha * v.y, v.z));
    float lengthSquared = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lengthSquared > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lengthSquared) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(u.x);
    float phi = 6.28318530718 * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(1.0 - p1 * p1 - p2 * p2, 0.0)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(nh.z, 0.0)));
}

// The microfacet normal (view space) a glossy pixel reflects about. A sample whose
// reflection would point into the surface falls back to the surface normal (the mirror
// ray): such rays carry no light and would only hit the surface itself.
vec3 glossyReflectionNormal(ivec2 pixel, vec3 normalVS, float roughness, uint frameIndex) {
    float depth = texelFetch(depthTexture, pixel, 0).r;
    vec4 positionCS = vec4((vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0, depth, 1.0);
    vec4 positionVS = frame.inverseProjection * positionCS;
    vec3 toCamera = -normalize(positionVS.xyz / positionVS.w);
    // Orthonormal basis around the normal (Duff et al., JCGT 2017).
    float sign_ = normalVS.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sign_ + normalVS.z);
    float b = normalVS.x * normalVS.y * a;
    vec3 tangent = vec3(1.0 + sign_ * normalVS.x * normalVS.x * a, sign_ * b, -sign_ * normalVS.x);
    vec3 bitangent = vec3(b, sign_ + normalVS.y * normalVS.y * a, -normalVS.y);
    vec3 v = vec3(dot(toCamera, tangent), dot(toCamera, bitangent), dot(toCamera, normalVS));
    if (v.z <= 0.0)
        return normalVS; // seen edge-on or from behind: nothing to sample
    float alpha = roughness * roughness; // GGX width, as shading.glsl
    vec3 m = sampleGgxVisibleNormal(v, alpha, glossyRandom(pixel, frameIndex));
    vec3 microNormal = normalize(m.x * tangent + m.y * bitangent + m.z * normalVS);
    vec3 reflected = reflect(-toCamera, microNormal);
    return dot(reflected, normalVS) > 0.0 ? microNormal : normalVS;
}

#endif
