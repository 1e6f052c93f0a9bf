#version 460
#extension GL_GOOGLE_include_directive : require
// Forward pipeline's extra pass: the world normal + smoothness target SSR needs (the
// same values the G-buffer writes).
#include "scene_surface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outNormalMask;

void main() {
    outNormalMask = vec4(sceneNormal(inNormal), sceneSmoothnessForSsr(sceneRoughness(inWorldPosition)));
}
