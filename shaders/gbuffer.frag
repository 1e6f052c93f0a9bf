#version 460
#extension GL_GOOGLE_include_directive : require
// G-buffer: albedo (sRGB target), material (metallic, roughness), world normal +
// smoothness for SSR.
#include "frame_uniforms.glsl"
#include "scene_surface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outMaterial;
layout(location = 2) out vec4 outNormalMask;

void main() {
    float roughness = sceneRoughness(inWorldPosition);
    outAlbedo = vec4(sceneBaseColor(inUv).rgb, 1.0);
    outMaterial = vec4(draw.params.x, roughness, 0.0, 1.0);
    outNormalMask = vec4(sceneNormal(inNormal), sceneSmoothnessForSsr(roughness));
}
