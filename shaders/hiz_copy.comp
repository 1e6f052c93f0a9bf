#version 460
// Hi-Z level 0: a copy of the depth buffer (clip-space depth) into the R32F pyramid. With
// reversed-Z input (constant 0) it stores 1 - depth, the standard convention, which is
// also how the SSR pass converts a reversed depth buffer before tracing.
layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool kReversedDepth = false;
layout(set = 0, binding = 0) uniform sampler2D depthTexture;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D level0;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(level0))))
        return;
    float depth = texelFetch(depthTexture, p, 0).r;
    imageStore(level0, p, vec4(kReversedDepth ? 1.0 - depth : depth));
}
