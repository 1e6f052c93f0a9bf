#version 460
#extension GL_GOOGLE_include_directive : require
// SSR's composite: replaces the environment's specular term, which lighting/forward
// shading put into the scene colour, by the SSR reflection, weighted by its confidence:
//   colour = scene + confidence * W * (reflection - environmentSpecular(R, roughness))
// W (the split-sum specular weight: Schlick Fresnel with F0 from metallic and base
// colour, and the roughness) comes from shading's specular target, so a reflection
// never adds more light than the environment term it replaces. Misses (confidence 0)
// keep the environment. Mode 1 is the article's composite, scene + reflection at full
// strength, kept for comparison.
#define GLINT_ENVIRONMENT_BINDING 7 // 7, 8, 9: the environment map (environment.glsl)
#include "environment.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const int kMode = 0;

layout(set = 0, binding = 1) uniform sampler2D sceneColorTexture;
layout(set = 0, binding = 2) uniform sampler2D depthTexture;
layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;
layout(set = 0, binding = 4) uniform sampler2D specularTexture; // rgb: specular weight, a: roughness
layout(set = 0, binding = 5, rgba16f) uniform readonly image2D reflectionImage; // rgb colour, a confidence
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2D outputImage;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(frame.viewport.xy))))
        return;
    vec4 color = texelFetch(sceneColorTexture, pixel, 0);
    vec4 reflection = imageLoad(reflectionImage, pixel);
    if (kMode == 1) {
        imageStore(outputImage, pixel,
                   texelFetch(normalMaskTexture, pixel, 0).w > 0.0 ? color + vec4(reflection.rgb, 0.0)
                                                                   : color);
        return;
    }
    if (reflection.a <= 0.0) { // not traced, missed or faded out: the environment stays
        imageStore(outputImage, pixel, color);
        return;
    }
    vec4 specular = texelFetch(specularTexture, pixel, 0);
    float depth = texelFetch(depthTexture, pixel, 0).r;
    vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
    vec3 v = normalize(frame.cameraPosition.xyz - world.xyz / world.w);
    vec3 n = normalize(texelFetch(normalMaskTexture, pixel, 0).xyz);
    float roughness = clamp(specular.a, 0.04, 1.0); // as shadeSurface clamps it
    vec3 environmentTerm = environmentSpecular(reflect(-v, n), roughness);
    vec3 replaced = reflection.a * specular.rgb * (reflection.rgb - environmentTerm);
    imageStore(outputImage, pixel, vec4(color.rgb + replaced, color.a));
}
