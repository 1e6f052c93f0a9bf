// glint's environment: a procedural sky (ground, horizon, zenith and a glow around the
// sun) used as the background, for image-based lighting and as the SSR fallback. The
// pre-filtered version for rough specular is an analytic blur: the sky only varies with
// elevation and the angle to the sun, so convolving it with a lobe of width ~alpha
// widens its transitions and pulls it toward its hemisphere average, which is what
// prefilteredEnvironment does (alpha = roughness^2, GGX's lobe width). Diffuse
// irradiance is the same blur at full width. Every pass that shades with the
// environment includes this file, so background, IBL and SSR fallback agree.
#ifndef GLINT_ENVIRONMENT_GLSL
#define GLINT_ENVIRONMENT_GLSL

#include "frame_uniforms.glsl"

const vec3 kSkyZenith = vec3(0.16, 0.30, 0.65);
const vec3 kSkyHorizon = vec3(0.60, 0.66, 0.75);
const vec3 kGroundColor = vec3(0.12, 0.11, 0.10);

// `blur` in [0, 1]: 0 the sharp sky, 1 its cosine-weighted (diffuse) convolution.
vec3 blurredSky(vec3 direction, float blur) {
    vec3 d = normalize(direction);
    float width = mix(0.04, 1.2, blur);
    float above = smoothstep(-width, width, d.y);
    vec3 sky = mix(kSkyHorizon, kSkyZenith, smoothstep(0.0, 0.5 + blur, max(d.y, 0.0)));
    vec3 sun = -normalize(frame.lightDirection.xyz);
    float sunPower = mix(64.0, 2.0, blur);
    vec3 glow = frame.lightColor.rgb * 0.05 * pow(max(dot(d, sun), 0.0), sunPower) * mix(1.0, 0.3, blur);
    vec3 average = mix(kGroundColor, 0.5 * (kSkyHorizon + kSkyZenith), smoothstep(-1.0, 1.0, d.y));
    return mix(mix(kGroundColor, sky + glow, above), average, blur * blur);
}

vec3 environment(vec3 direction) {
    return blurredSky(direction, 0.0);
}
vec3 prefilteredEnvironment(vec3 direction, float roughness) {
    float alpha = roughness * roughness;
    return blurredSky(direction, clamp(alpha * 1.5, 0.0, 1.0));
}
vec3 environmentIrradiance(vec3 normal) {
    return blurredSky(normal, 1.0);
}

// The split-sum's scale and bias of F0 for environment specular, in the analytic fit
// of Karis ("Physically Based Shading on Mobile", 2014): the directional albedo of GGX
// with Schlick Fresnel and the roughness.
vec3 environmentBrdf(vec3 f0, float roughness, float nDotV) {
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * nDotV)) * r.x + r.y;
    vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
    return f0 * ab.x + ab.y;
}

// The view ray through a pixel centre, in world space.
vec3 viewDirectionAt(vec2 pixel) {
    vec2 ndc = (pixel + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    vec4 far = frame.inverseViewProjection * vec4(ndc, 1.0, 1.0);
    return normalize(far.xyz / far.w - frame.cameraPosition.xyz);
}

#endif
