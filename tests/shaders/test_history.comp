#version 460
// Test shader: current = previous + 1, so after N frames every texel holds N.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D previous;
layout(set = 0, binding = 1, r32ui) uniform writeonly uimage2D current;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(current))))
        return;
    imageStore(current, p, imageLoad(previous, p) + uvec4(1));
}
