#include "shading_model.h"

#include <algorithm>
#include <cmath>

namespace glint::reference {
namespace {

constexpr float kPi = 3.14159265359f;
const glm::vec3 kSkyZenith(0.16f, 0.30f, 0.65f);
const glm::vec3 kSkyHorizon(0.60f, 0.66f, 0.75f);
const glm::vec3 kGroundColor(0.12f, 0.11f, 0.10f);

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float distributionGgx(float nDotH, float alpha) {
    const float a2 = alpha * alpha;
    const float d = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

float visibilitySmithSchlick(float nDotV, float nDotL, float roughness) {
    const float k = (roughness + 1.0f) * (roughness + 1.0f) / 8.0f;
    const float gv = nDotV / (nDotV * (1.0f - k) + k);
    const float gl = nDotL / (nDotL * (1.0f - k) + k);
    return gv * gl / std::max(4.0f * nDotV * nDotL, 1e-4f);
}

glm::vec3 fresnelSchlick(float cosTheta, glm::vec3 f0) {
    return f0 + (1.0f - f0) * std::pow(1.0f - cosTheta, 5.0f);
}

float srgbEncode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

} // namespace

glm::vec3 blurredSky(const Lighting& lighting, glm::vec3 direction, float blur) {
    const glm::vec3 d = glm::normalize(direction);
    const float width = glm::mix(0.04f, 1.2f, blur);
    const float above = smoothstep(-width, width, d.y);
    const glm::vec3 sky =
        glm::mix(kSkyHorizon, kSkyZenith, smoothstep(0.0f, 0.5f + blur, std::max(d.y, 0.0f)));
    const glm::vec3 sun = -glm::normalize(lighting.lightDirection);
    const float sunPower = glm::mix(64.0f, 2.0f, blur);
    const glm::vec3 glow = lighting.lightColor * 0.05f *
                           std::pow(std::max(glm::dot(d, sun), 0.0f), sunPower) * glm::mix(1.0f, 0.3f, blur);
    const glm::vec3 average =
        glm::mix(kGroundColor, 0.5f * (kSkyHorizon + kSkyZenith), smoothstep(-1.0f, 1.0f, d.y));
    return glm::mix(glm::mix(kGroundColor, sky + glow, above), average, blur * blur);
}

glm::vec3 environmentRadiance(const Lighting& lighting, glm::vec3 direction) {
    if (lighting.environment)
        return lighting.environment->radiance(direction);
    return blurredSky(lighting, direction, 0.0f);
}

glm::vec3 environmentSpecular(const Lighting& lighting, glm::vec3 direction, float roughness) {
    if (lighting.environment)
        return lighting.environment->specular(direction, roughness);
    const float alpha = roughness * roughness;
    return blurredSky(lighting, direction, std::clamp(alpha * 1.5f, 0.0f, 1.0f));
}

glm::vec3 environmentIrradiance(const Lighting& lighting, glm::vec3 normal) {
    if (lighting.environment)
        return lighting.environment->irradiance(normal);
    return blurredSky(lighting, normal, 1.0f);
}

glm::vec3 environmentBrdf(glm::vec3 f0, float roughness, float nDotV) {
    const glm::vec4 c0(-1.0f, -0.0275f, -0.572f, 0.022f);
    const glm::vec4 c1(1.0f, 0.0425f, 1.04f, -0.04f);
    const glm::vec4 r = roughness * c0 + c1;
    const float a004 = std::min(r.x * r.x, std::exp2(-9.28f * nDotV)) * r.x + r.y;
    const glm::vec2 ab = glm::vec2(-1.04f, 1.04f) * a004 + glm::vec2(r.z, r.w);
    return f0 * ab.x + ab.y;
}

ShadedPoint shadeSurface(const SurfacePoint& s, glm::vec3 viewer, const Lighting& lighting) {
    const glm::vec3 n = s.normal;
    const glm::vec3 v = glm::normalize(viewer - s.position);
    const glm::vec3 l = glm::normalize(-lighting.lightDirection);
    const glm::vec3 h = glm::normalize(v + l);
    const float nDotL = std::max(glm::dot(n, l), 0.0f);
    const float nDotV = std::max(glm::dot(n, v), 1e-4f);
    const float nDotH = std::max(glm::dot(n, h), 0.0f);
    const float roughness = shadingRoughness(s.roughness);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.albedo, s.metallic);
    const glm::vec3 f = fresnelSchlick(std::max(glm::dot(h, v), 0.0f), f0);
    const glm::vec3 specular =
        distributionGgx(nDotH, roughness * roughness) * visibilitySmithSchlick(nDotV, nDotL, roughness) * f;
    const glm::vec3 diffuse = (1.0f - f) * (1.0f - s.metallic) * s.albedo / kPi;
    const glm::vec3 direct = (diffuse + specular) * lighting.lightColor * nDotL;

    ShadedPoint out;
    out.specularWeight = environmentBrdf(f0, roughness, nDotV);
    const glm::vec3 diffuseIbl =
        (1.0f - out.specularWeight) * (1.0f - s.metallic) * s.albedo * environmentIrradiance(lighting, n);
    const glm::vec3 specularIbl =
        out.specularWeight * environmentSpecular(lighting, glm::reflect(-v, n), roughness);
    out.withoutSpecularIbl = direct + diffuseIbl;
    out.color = out.withoutSpecularIbl + specularIbl;
    return out;
}

glm::vec3 displayEncoded(glm::vec3 x) {
    const glm::vec3 t = glm::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
    return {srgbEncode(t.x), srgbEncode(t.y), srgbEncode(t.z)};
}

} // namespace glint::reference
