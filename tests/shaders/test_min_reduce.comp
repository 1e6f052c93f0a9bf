#version 460
// Test shader: mip N = min of the 2x2 texels of mip N-1 (even sizes only).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D source;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D destination;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(destination))))
        return;
    ivec2 s = p * 2;
    float m = min(min(imageLoad(source, s).r, imageLoad(source, s + ivec2(1, 0)).r),
                  min(imageLoad(source, s + ivec2(0, 1)).r, imageLoad(source, s + ivec2(1, 1)).r));
    imageStore(destination, p, vec4(m));
}
