#version 460
#extension GL_GOOGLE_include_directive : require
// The vertex shader of every scene pass (G-buffer, forward, normal/mask). One shader and
// a `precise` position (no contraction differences between pipelines) keep depth
// identical across passes, so the normal/mask pre-pass can depth-test against the
// forward pass's depth. (`invariant gl_Position` would say the same, but glslang emits
// it on a struct member, which the validation layer warns about.)
#include "frame_uniforms.glsl"
#include "scene_draw.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;

void main() {
    precise vec4 world = draw.model * vec4(inPosition, 1.0);
    outWorldPosition = world.xyz;
    outNormal = transpose(inverse(mat3(draw.model))) * inNormal;
    outUv = inUv;
    precise vec4 clip = frame.viewProjection * world;
    gl_Position = clip;
}
