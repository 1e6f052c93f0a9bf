#version 460
// SSR debug views from the hit buffer: 1 = hit mask (hit green, miss red, not traced
// blue, non-reflective: the scene darkened), 2 = heat map of depth samples per pixel
// normalized to the frame's maximum, with the colour ramp as a legend along the bottom.
layout(local_size_x = 8, local_size_y = 8) in;

layout(constant_id = 0) const int kView = 1;

layout(set = 0, binding = 0) uniform sampler2D sceneColorTexture;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D hitImage;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D outputImage;
layout(set = 0, binding = 3, std430) readonly buffer SsrStatistics {
    uint maxSamples;
    uint tracedPixels;
    uint hitPixels;
    uint totalSamplesLow;
    uint totalSamplesHigh;
} statistics;

// black -> blue -> cyan -> green -> yellow -> red -> white
vec3 heat(float t) {
    const vec3 stops[7] = vec3[](vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 1, 1), vec3(0, 1, 0), vec3(1, 1, 0),
                                 vec3(1, 0, 0), vec3(1, 1, 1));
    float x = clamp(t, 0.0, 1.0) * 6.0;
    int i = min(int(x), 5);
    return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(outputImage);
    if (any(greaterThanEqual(pixel, size)))
        return;
    vec4 hit = imageLoad(hitImage, pixel);
    vec3 scene = texelFetch(sceneColorTexture, pixel, 0).rgb;
    vec3 color;
    if (kView == 1) {
        color = hit.z == 3.0 ? vec3(0.1, 0.9, 0.1) : hit.z == 2.0 ? vec3(0.9, 0.1, 0.1)
              : hit.z == 1.0 ? vec3(0.1, 0.2, 0.9) : scene * 0.25;
    } else {
        int legendHeight = max(size.y / 40, 4);
        if (pixel.y >= size.y - legendHeight) {
            color = heat(float(pixel.x) / float(size.x - 1));
        } else {
            color = hit.z >= 2.0 ? heat(hit.w / float(max(statistics.maxSamples, 1u))) : scene * 0.15;
        }
    }
    imageStore(outputImage, pixel, vec4(color, 1.0));
}
