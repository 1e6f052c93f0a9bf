#version 460
// SSR temporal accumulation for glossy reflections: each glossy pixel averages this
// frame's stochastic reflection with its reprojected history.
//   reprojection: the pixel's world position (depth) through the previous frame's
//     view-projection, read bilinearly from the history; a history texel counts only when
//     its view distance and normal match this surface (disocclusion rejection);
//   clamping: the history is clamped to a box around this frame's 3x3 neighbourhood
//     (mean +- clampSigma standard deviations, widened for rougher, noisier pixels);
//   weight: 1 / (frames accumulated + 1), the history length capped by roughness (near
//     mirrors 8 frames, from roughness ~0.2 maxHistory) and shortened where the clamp
//     moved the history (the scene changed under it).
// Colour is kept premultiplied by the confidence (rgb * a, a), so misses and faded hits
// average in their share. Mirrors (roughness <= mirrorRoughness) and untraced pixels
// (smoothness 0, roughness above maxRoughness) pass through unchanged. Outputs are the history for the next
// frame: colour, info (frames, luminance mean and mean square, view distance) and normal + roughness.
//   hit reprojection (constant 0, SsrGlossy::hitReprojection): a reflection moves with
//     its reflected point, not with the surface (parallax). Where this frame's ray hit,
//     the history is also looked up where the virtual image of the hit (behind the
//     surface, at the hit's distance along the view ray) was in the previous frame, and
//     the lookup nearer this frame's neighbourhood mean is used (FidelityFX SSSR picks
//     between surface and hit reprojection the same way).
layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool kHitReprojection = false;

layout(set = 0, binding = 0, std140) uniform TemporalUniforms {
    mat4 viewProjection;
    mat4 inverseViewProjection;
    mat4 previousViewProjection;
    vec4 viewport;       // width, height, 1/width, 1/height
    vec4 parameters;     // mirrorRoughness, maxHistory, clampSigma, reset (1: ignore the history)
    vec4 maxRoughness;   // x: rougher surfaces are not traced (SsrSettings::maxRoughness)
    vec4 cameraPosition; // world space (hit reprojection)
} u;

layout(set = 0, binding = 1) uniform sampler2D rawTexture; // this frame's reflection (rgb, confidence)
layout(set = 0, binding = 2) uniform sampler2D depthTexture;
layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4) uniform sampler2D previousColor;
layout(set = 0, binding = 5) uniform sampler2D previousInfo;
layout(set = 0, binding = 6) uniform sampler2D previousNormal;
layout(set = 0, binding = 7, rgba16f) uniform writeonly image2D colorOut;
layout(set = 0, binding = 8, rgba32f) uniform writeonly image2D infoOut;
layout(set = 0, binding = 9, rgba16f) uniform writeonly image2D normalOut;
// The trace's hit buffer (ssr_hits.comp): hit uv, status (3: hit). Hit reprojection only.
layout(set = 0, binding = 10) uniform sampler2D hitTexture;

float luminance(vec3 c) {
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

vec4 premultiplied(vec4 reflection) {
    return vec4(reflection.rgb * reflection.a, reflection.a);
}

// Bilinear over the four history texels around `previousUv`, each weighted by whether it
// saw this surface (view distance `previousDistance`, this normal and roughness). Returns
// the weight found; history and info are normalized by it.
float reprojectHistory(vec2 previousUv, float previousDistance, vec3 normal, float roughness, ivec2 size,
                       out vec4 history, out vec4 historyInfo) {
    vec2 texel = previousUv * u.viewport.xy - 0.5;
    ivec2 base = ivec2(floor(texel));
    vec2 f = texel - vec2(base);
    history = vec4(0.0);
    historyInfo = vec4(0.0);
    float weightSum = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 offset = ivec2(i & 1, i >> 1);
        ivec2 q = base + offset;
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)))
            continue;
        vec4 info = texelFetch(previousInfo, q, 0);
        vec4 n = texelFetch(previousNormal, q, 0);
        bool sameSurface = info.x >= 1.0 && abs(info.w - previousDistance) <= 0.03 * previousDistance &&
                           dot(n.xyz, normal) >= 0.9 && abs(n.w - roughness) <= 0.1;
        if (!sameSurface)
            continue;
        vec2 bilinear = mix(1.0 - f, f, vec2(offset));
        float w = bilinear.x * bilinear.y;
        history += w * texelFetch(previousColor, q, 0);
        historyInfo += w * info;
        weightSum += w;
    }
    if (weightSum > 1e-3) {
        history /= weightSum;
        historyInfo /= weightSum;
    }
    return weightSum;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(u.viewport.xy);
    if (any(greaterThanEqual(pixel, size)))
        return;
    vec4 raw = texelFetch(rawTexture, pixel, 0);
    vec4 normalMask = texelFetch(normalMaskTexture, pixel, 0);
    float roughness = 1.0 - normalMask.w;
    float depth = texelFetch(depthTexture, pixel, 0).r;
    vec2 ndc = (vec2(pixel) + 0.5) * u.viewport.zw * 2.0 - 1.0;
    vec4 world = u.inverseViewProjection * vec4(ndc, depth, 1.0);
    world /= world.w;
    float distance_ = (u.viewProjection * world).w; // clip w: distance from the camera plane
    vec3 normal = normalMask.w > 0.0 ? normalize(normalMask.xyz) : vec3(0.0);
    float mirrorRoughness = u.parameters.x;
    vec4 current = premultiplied(raw);
    imageStore(normalOut, pixel, vec4(normal, roughness));
    if (normalMask.w <= 0.0 || roughness <= mirrorRoughness || roughness > u.maxRoughness.x) {
        // not glossy (a mirror, or not traced): no accumulation
        imageStore(colorOut, pixel, current);
        imageStore(infoOut, pixel, vec4(0.0, luminance(current.rgb), 0.0, distance_));
        return;
    }

    // Reprojection by the surface's motion.
    vec4 previousClip = u.previousViewProjection * world;
    vec4 history = vec4(0.0);
    vec4 historyInfo = vec4(0.0);
    float weightSum = 0.0;
    bool reset = u.parameters.w > 0.5 || previousClip.w <= 0.0;
    if (!reset)
        weightSum = reprojectHistory(previousClip.xy / previousClip.w * 0.5 + 0.5, previousClip.w, normal,
                                     roughness, size, history, historyInfo);

    // Neighbourhood statistics of this frame's samples.
    vec4 mean = vec4(0.0), meanSquare = vec4(0.0);
    float count = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = clamp(pixel + ivec2(x, y), ivec2(0), size - 1);
            vec4 s = premultiplied(texelFetch(rawTexture, q, 0));
            mean += s;
            meanSquare += s * s;
            count += 1.0;
        }
    mean /= count;

    vec4 hit = kHitReprojection ? texelFetch(hitTexture, pixel, 0) : vec4(0.0);
    if (kHitReprojection && !reset && hit.z == 3.0) {
        ivec2 hitPixel = clamp(ivec2(hit.xy * u.viewport.xy), ivec2(0), size - 1);
        vec4 hitWorld =
            u.inverseViewProjection * vec4(hit.xy * 2.0 - 1.0, texelFetch(depthTexture, hitPixel, 0).r, 1.0);
        float hitDistance = length(hitWorld.xyz / hitWorld.w - world.xyz);
        vec3 virtualPoint = world.xyz + normalize(world.xyz - u.cameraPosition.xyz) * hitDistance;
        vec4 virtualClip = u.previousViewProjection * vec4(virtualPoint, 1.0);
        vec4 hitHistory, hitInfo;
        float hitWeight = virtualClip.w > 0.0
                              ? reprojectHistory(virtualClip.xy / virtualClip.w * 0.5 + 0.5, previousClip.w,
                                                 normal, roughness, size, hitHistory, hitInfo)
                              : 0.0;
        if (hitWeight > 1e-3 && (weightSum <= 1e-3 || distance(hitHistory, mean) < distance(history, mean))) {
            history = hitHistory;
            historyInfo = hitInfo;
            weightSum = hitWeight;
        }
    }
    float frames = weightSum > 1e-3 ? historyInfo.x : 0.0;
    vec4 sigma = sqrt(max(meanSquare / count - mean * mean, 0.0));
    float roughFactor = clamp((roughness - mirrorRoughness) / 0.5, 0.0, 1.0);
    float gamma = u.parameters.z * mix(0.75, 1.5, roughFactor);
    if (frames > 0.0) {
        // The box has a floor: a 3x3 of one-sample rays often agrees exactly (all hit the
        // same object, or all miss) while the true average lies between, and a box of zero
        // width would discard a converged history every frame.
        vec4 extent = gamma * sigma + 0.02 + 0.1 * abs(mean);
        vec4 clamped = clamp(history, mean - extent, mean + extent);
        // A history just outside the box is noise in the box; only one well outside it,
        // where the scene changed, loses frames.
        vec4 outside = abs(clamped - history) / extent;
        float moved = max(max(outside.r, outside.g), max(outside.b, outside.a));
        frames *= clamp(1.5 - moved, 0.0, 1.0);
        history = clamped;
    }
    // Near-mirror lobes are narrow (little noise) and show motion sharply: a shorter
    // history; from roughness ~0.2 up the full one.
    float maxFrames = mix(min(8.0, u.parameters.y), u.parameters.y, clamp(roughFactor * 3.0, 0.0, 1.0));
    float accumulated = min(frames + 1.0, max(maxFrames, 1.0));
    float alpha = 1.0 / accumulated;
    vec4 color = frames > 0.0 ? mix(history, current, alpha) : current;
    float l = luminance(current.rgb);
    vec2 moments = frames > 0.0 ? mix(historyInfo.yz, vec2(l, l * l), alpha) : vec2(l, l * l);
    imageStore(colorOut, pixel, color);
    imageStore(infoOut, pixel, vec4(accumulated, moments, distance_));
}
