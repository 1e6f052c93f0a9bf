#version 460
#extension GL_GOOGLE_include_directive : require
// Forward shading: the same model as deferred lighting, straight from the material.
#include "frame_uniforms.glsl"
#include "scene_surface.glsl"
#include "shading.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outColor;

void main() {
    Surface s;
    s.position = inWorldPosition;
    s.albedo = sceneBaseColor(inUv).rgb;
    s.metallic = draw.params.x;
    s.roughness = draw.params.y;
    s.normal = sceneNormal(inNormal);
    outColor = vec4(shadeSurface(s, frame.cameraPosition.xyz, frame.lightDirection.xyz, frame.lightColor.rgb,
                                 frame.ambient.rgb), 1.0);
}
