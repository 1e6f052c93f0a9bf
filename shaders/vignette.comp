#version 460
// The vignette of docs/PASSES.md's worked example: darkens the HDR picture towards its
// corners. r is 0 at the centre and 1 in the corners; from `radius` outwards the colour
// fades smoothly to (1 - strength) of itself.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D colorTexture;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D outputImage;
layout(push_constant) uniform VignetteParams {
    float strength;
    float radius;
}
params;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 size = imageSize(outputImage);
    if (any(greaterThanEqual(p, size)))
        return;
    const vec2 uv = (vec2(p) + 0.5) / vec2(size);
    const float r = length(uv - 0.5) * 1.41421356;
    const float falloff = 1.0 - params.strength * smoothstep(params.radius, 1.0, r);
    const vec4 color = texelFetch(colorTexture, p, 0);
    imageStore(outputImage, p, vec4(color.rgb * falloff, color.a));
}
