#version 460
// glint-ceiling: every pixel walks its own ray through an R32F texture, one point-sampled
// fetch per step, one texel per step along the major axis (as the linear SSR tracer
// steps). Coherent: every ray has the same direction, so neighbouring lanes fetch
// neighbouring texels; divergent: each pixel's direction comes from a hash, so lanes of
// one subgroup scatter. The minimum is written so that no fetch can be optimised away.
layout(local_size_x_id = 0, local_size_y_id = 1) in;
layout(constant_id = 2) const bool kDivergent = false;

layout(set = 0, binding = 0) uniform sampler2D field;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D result;
layout(push_constant) uniform Params {
    ivec2 size;
    int steps;
}
params;

uint hash(uvec2 p) {
    uint h = p.x * 0x8da6b343u ^ p.y * 0xd8163841u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    return h ^ (h >> 15);
}

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, params.size)))
        return;
    vec2 dir = vec2(0.93, 0.37);
    if (kDivergent) {
        const float angle = float(hash(uvec2(p)) & 0xffffu) * (6.2831853 / 65536.0);
        dir = vec2(cos(angle), sin(angle));
    }
    dir /= max(abs(dir.x), abs(dir.y));
    const vec2 size = vec2(params.size);
    vec2 pos = vec2(p) + 0.5;
    float m = 1.0;
    for (int i = 0; i < params.steps; ++i) {
        pos += dir;
        m = min(m, texelFetch(field, ivec2(mod(pos, size)), 0).r); // wraps at the edges
    }
    imageStore(result, p, vec4(m));
}
