#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred lighting: shades every G-buffer pixel with the shared model.
#include "frame_uniforms.glsl"
#include "shading.glsl"

layout(set = 0, binding = 1) uniform sampler2D albedoTexture;
layout(set = 0, binding = 2) uniform sampler2D materialTexture;
layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4) uniform sampler2D depthTexture;

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(depthTexture, p, 0).r;
    if (depth >= 1.0) {
        outColor = frame.background;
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
    outColor = vec4(shadeSurface(s, frame.cameraPosition.xyz, frame.lightDirection.xyz, frame.lightColor.rgb,
                                 frame.ambient.rgb), 1.0);
}
