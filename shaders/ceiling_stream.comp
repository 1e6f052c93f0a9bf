#version 460
// glint-ceiling: memory bandwidth, one 16-byte read and one 16-byte write per thread.
layout(local_size_x = 256) in;
layout(set = 0, binding = 0) readonly buffer Source {
    vec4 source[];
};
layout(set = 0, binding = 1) writeonly buffer Destination {
    vec4 destination[];
};
layout(push_constant) uniform Params {
    uint count;
}
params;

void main() {
    const uint i = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 256u;
    if (i < params.count)
        destination[i] = source[i] * 0.5 + 0.25;
}
