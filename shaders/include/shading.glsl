// The one shading model of glint, shared by the deferred lighting pass and the forward
// pass so both pipelines produce the same image: GGX specular with Smith-Schlick
// visibility and Schlick Fresnel, Lambert diffuse, one directional light, and
// image-based lighting from the environment (environment.glsl): diffuse irradiance and
// pre-filtered specular weighted by the split-sum BRDF.
#ifndef GLINT_SHADING_GLSL
#define GLINT_SHADING_GLSL

#include "environment.glsl"

const float kPi = 3.14159265359;

struct Surface {
    vec3 albedo;
    vec3 normal; // world space, normalized
    float metallic;
    float roughness;
    vec3 position; // world space
};

// What shading hands to SSR's composite besides the colour: the weight of the
// environment specular term (F0 from metallic and base colour, Schlick Fresnel,
// roughness), so the composite can replace that term by the SSR reflection.
struct Shaded {
    vec3 color;
    vec3 specularWeight;
};

float distributionGgx(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

float visibilitySmithSchlick(float nDotV, float nDotL, float roughness) {
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    float gv = nDotV / (nDotV * (1.0 - k) + k);
    float gl = nDotL / (nDotL * (1.0 - k) + k);
    return gv * gl / max(4.0 * nDotV * nDotL, 1e-4);
}

vec3 fresnelSchlick(float cosTheta, vec3 f0) {
    return f0 + (1.0 - f0) * pow(1.0 - cosTheta, 5.0);
}

Shaded shadeSurface(Surface s, vec3 cameraPosition, vec3 lightDirection, vec3 lightColor) {
    vec3 n = s.normal;
    vec3 v = normalize(cameraPosition - s.position);
    vec3 l = normalize(-lightDirection);
    vec3 h = normalize(v + l);
    float nDotL = max(dot(n, l), 0.0);
    float nDotV = max(dot(n, v), 1e-4);
    float nDotH = max(dot(n, h), 0.0);
    float roughness = clamp(s.roughness, 0.04, 1.0);
    vec3 f0 = mix(vec3(0.04), s.albedo, s.metallic);
    vec3 f = fresnelSchlick(max(dot(h, v), 0.0), f0);
    vec3 specular =
        distributionGgx(nDotH, roughness * roughness) * visibilitySmithSchlick(nDotV, nDotL, roughness) * f;
    vec3 diffuse = (1.0 - f) * (1.0 - s.metallic) * s.albedo / kPi;
    vec3 direct = (diffuse + specular) * lightColor * nDotL;

    Shaded out_;
    out_.specularWeight = environmentBrdf(f0, roughness, nDotV);
    vec3 diffuseIbl = (1.0 - out_.specularWeight) * (1.0 - s.metallic) * s.albedo * environmentIrradiance(n);
    vec3 specularIbl = out_.specularWeight * environmentSpecular(reflect(-v, n), roughness);
    out_.color = direct + diffuseIbl + specularIbl;
    return out_;
}

#endif
