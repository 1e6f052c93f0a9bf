#version 460
// Writes a pattern every texel of which the test can predict exactly.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D outImage;
layout(push_constant) uniform Params { uvec2 size; uint seed; } params;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, params.size)))
        return;
    uint r = (p.x * 7u + params.seed) & 255u;
    uint g = (p.y * 13u) & 255u;
    uint b = (p.x ^ p.y) & 255u;
    imageStore(outImage, ivec2(p), vec4(r, g, b, 255u) / 255.0);
}
