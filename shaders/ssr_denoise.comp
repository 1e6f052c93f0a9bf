#version 460
// SSR spatial denoise for glossy reflections: an edge-aware blur of the accumulated
// (premultiplied) reflection over a 5x5 grid of taps spaced to cover the radius. The
// radius follows roughness (a rougher lobe is blurrier anyway, so blurring it hides noise
// without losing detail) and shrinks as 1/sqrt(frames accumulated) (an average of N
// frames has 1/sqrt(N) of the noise). Taps weigh by distance (Gaussian), view distance,
// normal and roughness, so the blur stops at silhouettes, creases and material edges.
// Output: the reflection un-premultiplied (rgb, confidence), as ssr_composite.comp reads
// it. Mirrors and untraced pixels get this frame's raw reflection, bit for bit. A radius
// of 0 (push constant) only un-premultiplies: the accumulated view.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 1) uniform sampler2D rawTexture;
layout(set = 0, binding = 2) uniform sampler2D accumulatedTexture; // premultiplied rgb * a, a
layout(set = 0, binding = 3) uniform sampler2D infoTexture;        // frames, moments, view distance
layout(set = 0, binding = 4) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D outputImage;

layout(push_constant) uniform DenoiseParams {
    float maxRadius;       // pixels, at roughness >= mirrorRoughness + 0.5 and one frame
    float mirrorRoughness; // at or below: passed through
    float maxRoughness;    // above: not traced, passed through
} params;

vec4 unpremultiplied(vec4 c, vec4 fallback) {
    return c.a > 1e-4 ? vec4(c.rgb / c.a, c.a) : vec4(fallback.rgb, 0.0);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(outputImage);
    if (any(greaterThanEqual(pixel, size)))
        return;
    vec4 raw = texelFetch(rawTexture, pixel, 0);
    vec4 normalMask = texelFetch(normalMaskTexture, pixel, 0);
    float roughness = 1.0 - normalMask.w;
    if (normalMask.w <= 0.0 || roughness <= params.mirrorRoughness || roughness > params.maxRoughness) {
        imageStore(outputImage, pixel, raw);
        return;
    }
    vec4 center = texelFetch(accumulatedTexture, pixel, 0);
    vec4 info = texelFetch(infoTexture, pixel, 0);
    float roughFactor = clamp((roughness - params.mirrorRoughness) / 0.5, 0.0, 1.0);
    float radius = params.maxRadius * roughFactor * inversesqrt(max(info.x, 1.0));
    if (radius < 0.5) {
        imageStore(outputImage, pixel, unpremultiplied(center, raw));
        return;
    }
    vec3 normal = normalize(normalMask.xyz);
    float spacing = radius * 0.5; // taps at -2..2 spacings
    float sigma = max(radius * 0.5, 0.5);
    vec4 sum = vec4(0.0);
    float weightSum = 0.0;
    for (int y = -2; y <= 2; ++y)
        for (int x = -2; x <= 2; ++x) {
            vec2 offset = vec2(x, y) * spacing;
            ivec2 q = pixel + ivec2(round(offset));
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)))
                continue;
            vec4 nm = texelFetch(normalMaskTexture, q, 0);
            float r = 1.0 - nm.w;
            if (nm.w <= 0.0 || r <= params.mirrorRoughness || r > params.maxRoughness)
                continue; // not glossy: another material
            vec4 qi = texelFetch(infoTexture, q, 0);
            float wDistance = exp(-dot(offset, offset) / (2.0 * sigma * sigma));
            float wDepth = exp(-abs(qi.w - info.w) / (0.02 * info.w + 1e-4));
            float wNormal = pow(max(dot(normalize(nm.xyz), normal), 0.0), 32.0);
            float wRoughness = exp(-abs(r - roughness) / 0.05);
            float w = wDistance * wDepth * wNormal * wRoughness;
            sum += w * texelFetch(accumulatedTexture, q, 0);
            weightSum += w;
        }
    vec4 filtered = weightSum > 0.0 ? sum / weightSum : center; // the centre tap has weight 1
    imageStore(outputImage, pixel, unpremultiplied(filtered, raw));
}
