// Half-resolution SSR to full resolution (issue #12 item 5). Each 2x2 quad traced one ray,
// from its representative pixel (quadRepresentative). A full-resolution pixel that traces
// blends the results of its own quad and the three neighbouring quads on its side, each
// weighted by the distance to the representative, how close its view depth is (a
// different surface behind or in front gets almost nothing) and how well the normals
// agree (an edge between two faces). Its own quad always counts, so a pixel whose
// neighbours all differ still gets a result. Untraced pixels get the trace's untraced
// output (zero). The instrumented variant takes the status of the heaviest sample and, for
// a hit, the weighted mean of the hit points of the samples that hit (the points of the
// quads around a pixel bracket its own, to first order, like its colour).
#include "ssr_common.glsl"
#include "ssr_tiles.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4) uniform sampler2D halfReflection;
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D reflectionImage;
#if SSR_INSTRUMENTED
layout(set = 0, binding = 6) uniform sampler2D halfHits;
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D hitImage;
#endif

layout(push_constant) uniform UpsampleParams {
    float maxRoughness;
} params;

// Relative view-depth difference at which a sample's weight has dropped to 1/e.
const float kDepthTolerance = 0.02;
const float kNormalPower = 16.0;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 screen = ivec2(frame.viewport.xy);
    if (any(greaterThanEqual(pixel, screen)))
        return;
    vec4 normalAndSmoothness = texelFetch(normalMaskTexture, pixel, 0);
    if (!ssrTraces(normalAndSmoothness, params.maxRoughness)) {
        imageStore(reflectionImage, pixel, vec4(0.0));
#if SSR_INSTRUMENTED
        imageStore(hitImage, pixel, vec4(0.0)); // status 0: not reflective
#endif
        return;
    }
    ivec2 halfSize = (screen + 1) / 2;
    ivec2 quad = pixel / 2;
    ivec2 side = ivec2((pixel.x & 1) == 1 ? 1 : -1, (pixel.y & 1) == 1 ? 1 : -1);
    vec3 normal = normalize(normalAndSmoothness.xyz);
    float distance = viewDistance(texelFetch(depthTexture, pixel, 0).r);
    vec4 sum = vec4(0.0);
    float total = 0.0;
    float heaviest = -1.0;
    vec4 heaviestHit = vec4(0.0);
    vec2 hitSum = vec2(0.0);
    float hitTotal = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 q = quad + ivec2(i & 1, i >> 1) * side;
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, halfSize)))
            continue;
        ivec2 r = quadRepresentative(normalMaskTexture, q, screen, params.maxRoughness);
        vec4 other = texelFetch(normalMaskTexture, r, 0);
        if (!ssrTraces(other, params.maxRoughness))
            continue;
        vec2 offset = vec2(r - pixel);
        float w = 1.0 / (1.0 + dot(offset, offset));
        float otherDistance = viewDistance(texelFetch(depthTexture, r, 0).r);
        w *= exp(-abs(otherDistance - distance) / (kDepthTolerance * distance));
        w *= pow(max(dot(normal, normalize(other.xyz)), 0.0), kNormalPower);
        if (i == 0)
            w = max(w, 1e-6); // the own quad always contributes
        sum += w * texelFetch(halfReflection, q, 0);
        total += w;
#if SSR_INSTRUMENTED
        vec4 hit = texelFetch(halfHits, q, 0);
        if (w > heaviest) {
            heaviest = w;
            heaviestHit = hit;
        }
        if (hit.z == 3.0) { // status hit
            hitSum += w * hit.xy;
            hitTotal += w;
        }
#endif
    }
    imageStore(reflectionImage, pixel, sum / total);
#if SSR_INSTRUMENTED
    if (heaviestHit.z == 3.0)
        heaviestHit.xy = hitSum / hitTotal;
    imageStore(hitImage, pixel, heaviestHit);
#endif
}
