// What the SSR trace and its tile classification agree on: which pixels trace. The
// classification lists every tile holding one such pixel, so the predicate must be the
// same expression in both shaders.
#ifndef GLINT_SSR_TILES_GLSL
#define GLINT_SSR_TILES_GLSL

// normalAndSmoothness.w = smoothness: 0 for background (sky) and surfaces SSR must not
// trace; rougher than the cut-off is not traced either (the environment term stays).
bool ssrTraces(vec4 normalAndSmoothness, float maxRoughness) {
    float roughness = 1.0 - normalAndSmoothness.w;
    return !(normalAndSmoothness.w <= 0.0 || roughness > maxRoughness);
}

#endif
