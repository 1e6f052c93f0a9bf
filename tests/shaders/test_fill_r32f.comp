#version 460
// Test shader: a depth-like pattern the test can recompute on the CPU.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform writeonly image2D destination;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(destination))))
        return;
    imageStore(destination, p, vec4(float((p.x * 37 + p.y * 91) % 101) / 101.0));
}
