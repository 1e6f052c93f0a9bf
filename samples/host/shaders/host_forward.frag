#version 460
#extension GL_GOOGLE_include_directive : require
// glint-host's forward shading. The lighting is glint's shading model (shading.glsl and
// its environment, the code glint-forward's forward.frag runs), so both samples shade the
// same image. Unlike glint-forward, which draws a separate normal/mask pre-pass, the host
// writes everything SSR reads in this one pass, as a renderer with its own MRT layout
// would: colour, the environment specular weight + roughness, world normal + smoothness.
#include "frame_uniforms.glsl"
#include "scene_surface.glsl"
#include "shading.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outSpecular;
layout(location = 2) out vec4 outNormalMask;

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
    outNormalMask = vec4(s.normal, sceneSmoothnessForSsr(s.roughness));
}
