#version 460
#extension GL_GOOGLE_include_directive : require
// glint-host's scene vertex shader. It reads glint's uniform and per-draw layouts
// (frame_uniforms.glsl, scene_draw.glsl) because its fragment shader shades with glint's
// model; the position math is glint's scene.vert's, `precise` included, so the depth the
// host rasterizes equals glint-forward's and the two images can be compared.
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
