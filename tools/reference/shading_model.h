#pragma once
// glint's shading model on the CPU: a line-by-line port of shaders/include/shading.glsl
// and shaders/include/environment.glsl's procedural sky (its analytic pre-filter, the
// split-sum BRDF fit), so the ray-traced reference shades every surface it sees exactly
// as the lighting pass would. Change those shaders and this file together. With an HDR
// environment map (--environment) the environment functions read its CPU bake
// (environment_lighting.h) instead of the procedural sky, as the shaders do.
#include "environment_lighting.h"
#include "scene/frame_uniforms.h"

#include <glm/glm.hpp>

namespace glint::reference {

// What the shaders read from FrameUniforms for shading.
struct Lighting {
    glm::vec3 lightDirection{0.0f, -1.0f, 0.0f};      // the way light travels, normalized
    glm::vec3 lightColor{1.0f};                       // colour x intensity
    const EnvironmentLighting* environment = nullptr; // nullptr: the procedural sky
    static Lighting fromUniforms(const scene::FrameUniforms& u,
                                 const EnvironmentLighting* environment = nullptr) {
        return {glm::vec3(u.lightDirection), glm::vec3(u.lightColor), environment};
    }
};

struct SurfacePoint {
    glm::vec3 albedo{1.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f}; // world space, unit, facing the viewer
    float metallic = 0.0f;
    float roughness = 1.0f; // as the G-buffer stores it (before shading's clamp)
    glm::vec3 position{0.0f};
};

struct ShadedPoint {
    glm::vec3 color{0.0f};          // direct + diffuse IBL + specular IBL (the environment's)
    glm::vec3 specularWeight{0.0f}; // split-sum weight of the environment specular term
    glm::vec3 withoutSpecularIbl{0.0f};
};

glm::vec3 blurredSky(const Lighting& lighting, glm::vec3 direction, float blur);
glm::vec3 environmentRadiance(const Lighting& lighting, glm::vec3 direction);
glm::vec3 environmentSpecular(const Lighting& lighting, glm::vec3 direction, float roughness);
glm::vec3 environmentIrradiance(const Lighting& lighting, glm::vec3 normal);
glm::vec3 environmentBrdf(glm::vec3 f0, float roughness, float nDotV);

// shadeSurface() of shading.glsl, seen from `viewer`.
ShadedPoint shadeSurface(const SurfacePoint& s, glm::vec3 viewer, const Lighting& lighting);

// shadeSurface's roughness clamp, shared by the reflection lobe and the composite.
inline float shadingRoughness(float roughness) {
    return glm::clamp(roughness, 0.04f, 1.0f);
}

// composite.frag's display transform at exposure 1: ACES fit, then sRGB encoding; [0, 1].
glm::vec3 displayEncoded(glm::vec3 linearHdr);

} // namespace glint::reference
