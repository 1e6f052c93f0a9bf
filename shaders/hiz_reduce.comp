#version 460
// Hi-Z level N from level N-1: the minimum depth of the texels below. Where the level
// below has an odd width (height), a texel takes 3 columns (rows) instead of 2, so the
// last column is never dropped and rays cannot leak through it at non-power-of-two
// sizes (3x3 at worst). Texels taken twice by neighbours only make the minimum safer.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D below;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D level;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(level))))
        return;
    ivec2 belowSize = imageSize(below);
    ivec2 extent = ivec2(2) + (belowSize & ivec2(1)); // 2 or 3 texels per axis
    ivec2 base = p * 2;
    float m = 1.0;
    for (int y = 0; y < extent.y; ++y)
        for (int x = 0; x < extent.x; ++x)
            m = min(m, imageLoad(below, min(base + ivec2(x, y), belowSize - 1)).r);
    imageStore(level, p, vec4(m));
}
