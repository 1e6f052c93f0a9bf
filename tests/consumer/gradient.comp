#version 460
// The consumer's own shader: a horizontal HDR ramp 0 -> 1 in every channel.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform writeonly image2D target;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (any(greaterThanEqual(p, size)))
        return;
    float v = float(p.x) / float(size.x - 1);
    imageStore(target, p, vec4(v, v, v, 1.0));
}
