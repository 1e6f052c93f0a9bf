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

// Half-resolution tracing traces one pixel per 2x2 quad: the first of its pixels (in the
// order top-left, top-right, bottom-left, bottom-right) that traces, so a quad with any
// pixel to trace always has a ray, and the upsample finds the pixel again by the same rule.
// Returns the quad's top-left pixel when none of them traces.
ivec2 quadRepresentative(sampler2D normalMask, ivec2 quad, ivec2 size, float maxRoughness) {
    for (int i = 0; i < 4; ++i) {
        ivec2 p = quad * 2 + ivec2(i & 1, i >> 1);
        if (all(lessThan(p, size)) && ssrTraces(texelFetch(normalMask, p, 0), maxRoughness))
            return p;
    }
    return quad * 2;
}

#endif
