// glint's environment: used as the background, for image-based lighting and as the SSR
// fallback. Either an HDR environment map (an equirect file, passes/common/environment_map) or, by
// default, a procedural sky (ground, horizon, zenith and a glow around the sun).
//
// A shader that can shade with a map defines GLINT_ENVIRONMENT_BINDING (first of three
// bindings: radiance, GGX pre-filtered specular, diffuse irradiance) before including this
// file; the pass then sets specialization constant 64 (kEnvironmentMap) when a map is
// bound. Everything else calls environmentRadiance / environmentSpecular /
// environmentIrradiance and gets whichever environment the frame has.
//
// The procedural sky's pre-filtered version for rough specular is an analytic blur: the sky only varies with
// elevation and the angle to the sun, so convolving it with a lobe of width ~alpha
// widens its transitions and pulls it toward its hemisphere average, which is what
// environmentSpecular does (alpha = roughness^2, GGX's lobe width). Diffuse
// irradiance is the same blur at full width. Every pass that shades with the
// environment includes this file, so background, IBL and SSR fallback agree.
#ifndef GLINT_ENVIRONMENT_GLSL
#define GLINT_ENVIRONMENT_GLSL

#include "equirect.glsl"
#include "frame_uniforms.glsl"

#ifdef GLINT_ENVIRONMENT_BINDING
layout(constant_id = 64) const bool kEnvironmentMap = false;
layout(set = 0, binding = GLINT_ENVIRONMENT_BINDING) uniform sampler2D environmentRadianceMap;
layout(set = 0, binding = GLINT_ENVIRONMENT_BINDING + 1) uniform sampler2D environmentSpecularMap;
layout(set = 0, binding = GLINT_ENVIRONMENT_BINDING + 2) uniform sampler2D environmentIrradianceMap;
#endif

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

// Radiance arriving from `direction` (the background).
vec3 environmentRadiance(vec3 direction) {
#ifdef GLINT_ENVIRONMENT_BINDING
    if (kEnvironmentMap)
        return textureLod(environmentRadianceMap, equirectUv(direction), 0.0).rgb;
#endif
    return blurredSky(direction, 0.0);
}

// The environment pre-filtered by a GGX lobe of this roughness around `direction` (the
// reflection vector): the split-sum's first factor. The map's mip m holds roughness
// m / (levels - 1); between two mips the sampler interpolates.
vec3 environmentSpecular(vec3 direction, float roughness) {
#ifdef GLINT_ENVIRONMENT_BINDING
    if (kEnvironmentMap) {
        float lastLevel = float(textureQueryLevels(environmentSpecularMap) - 1);
        return textureLod(environmentSpecularMap, equirectUv(direction), clamp(roughness, 0.0, 1.0) * lastLevel)
            .rgb;
    }
#endif
    float alpha = roughness * roughness;
    return blurredSky(direction, clamp(alpha * 1.5, 0.0, 1.0));
}

// Cosine-weighted average of the radiance around `normal` (irradiance / pi): a white
// Lambertian surface under a constant environment L reflects L.
vec3 environmentIrradiance(vec3 normal) {
#ifdef GLINT_ENVIRONMENT_BINDING
    if (kEnvironmentMap)
        return textureLod(environmentIrradianceMap, equirectUv(normal), 0.0).rgb;
#endif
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
