#version 460
#extension GL_GOOGLE_include_directive : require
// G-buffer: albedo (sRGB target), material (metallic, roughness), world normal + mask.
#include "frame_uniforms.glsl"
#include "scene_surface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outMaterial;
layout(location = 2) out vec4 outNormalMask;

void main() {
    outAlbedo = vec4(sceneBaseColor(inUv).rgb, 1.0);
    outMaterial = vec4(draw.params.x, draw.params.y, 0.0, 1.0);
    outNormalMask = vec4(sceneNormal(inNormal), draw.params.z);
}
