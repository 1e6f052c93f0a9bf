#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred lighting: shades every G-buffer pixel with the shared model; background
// pixels show the environment. Also writes the environment specular weight and
// roughness for SSR's composite (0 on background: nothing to replace).
#define GLINT_ENVIRONMENT_BINDING 5 // 5, 6, 7: the environment map (environment.glsl)
#include "frame_uniforms.glsl"
#include "shading.glsl"

layout(set = 0, binding = 1) uniform sampler2D albedoTexture;
layout(set = 0, binding = 2) uniform sampler2D materialTexture;
layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4) uniform sampler2D depthTexture;

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outSpecular;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(depthTexture, p, 0).r;
    if (depth >= 1.0) {
        outColor = vec4(environmentRadiance(viewDirectionAt(vec2(p))), 1.0);
        outSpecular = vec4(0.0);
        return;
    }
    vec2 ndc = (vec2(p) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
    Surface s;
    s.position = world.xyz / world.w;
    s.albedo = texelFetch(albedoTexture, p, 0).rgb;
    vec2 material = texelFetch(materialTexture, p, 0).rg;
    s.metallic = material.r;
    s.roughness = material.g;
    s.normal = normalize(texelFetch(normalMaskTexture, p, 0).xyz);
    Shaded shaded = shadeSurface(s, frame.cameraPosition.xyz, frame.lightDirection.xyz, frame.lightColor.rgb);
    outColor = vec4(shaded.color, 1.0);
    outSpecular = vec4(shaded.specularWeight, s.roughness);
}
