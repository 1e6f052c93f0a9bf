#version 460
#extension GL_GOOGLE_include_directive : require
// Forward shading: the same model as deferred lighting, straight from the material.
// Also writes the environment specular weight and roughness for SSR's composite.
#define GLINT_ENVIRONMENT_BINDING 2 // 2, 3, 4: the environment map (environment.glsl)
#include "frame_uniforms.glsl"
#include "scene_surface.glsl"
#include "shading.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outSpecular;

void main() {
    Surface s;
    s.position = inWorldPosition;
    s.albedo = sceneBaseColor(inUv).rgb;
    s.metallic = draw.params.x;
    s.roughness = sceneRoughness(inWorldPosition);
    s.normal = sceneNormal(inNormal);
    Shaded shaded = shadeSurface(s, frame.cameraPosition.xyz, frame.lightDirection.xyz, frame.lightColor.rgb);
    outColor = vec4(shaded.color, 1.0);
    outSpecular = vec4(shaded.specularWeight, s.roughness);
}
