#pragma once
// An HDR environment map (Radiance .hdr, equirect, y up) on the CPU, made as
// passes/common/environment_map bakes it on the device, so the reference shades with the
// same environment as glint's passes when --environment is given: the radiance (float16
// like the device's, with the same box-filtered mip chain), the GGX pre-filtered specular
// map (kEnvironmentSpecularLevels mips, one per roughness, split-sum, filtered importance
// sampling: a port of shaders/environment_prefilter.comp) and the diffuse irradiance
// map, each read with the device sampler's rules (bilinear, linear between mips,
// repeating around the horizon, clamped at the poles). Change those shaders and this
// file together. The reference's rays that leave the scene read the radiance itself.
#include "io/hdr_image.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace glint::reference {

// passes/common/environment_map.h's bake sizes (the reference does not link the passes;
// tests/image/reference_environment_test.cpp checks that they agree).
constexpr uint32_t kSpecularLevels = 6; // roughness 0, 0.2, ..., 1
constexpr uint32_t kSpecularMaxWidth = 1024, kSpecularMinWidth = 64;
constexpr uint32_t kIrradianceWidth = 32;
constexpr uint32_t kSpecularSamples = 128, kIrradianceSamples = 256;

// Rows of an image, top to bottom; mip chains as vectors of these.
struct EnvironmentImage {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> texels;
    glm::vec3 at(int x, int y) const { return texels[std::size_t(y) * width + std::size_t(x)]; }
};

// shaders/include/equirect.glsl.
glm::vec2 equirectUv(glm::vec3 direction);
glm::vec3 equirectDirection(glm::vec2 uv);

class EnvironmentLighting {
public:
    // `name` (the file) labels errors. `threads` 0: one per hardware thread.
    EnvironmentLighting(const io::HdrImage& image, const std::string& name, uint32_t threads = 0);
    static EnvironmentLighting load(const std::string& path, uint32_t threads = 0);

    glm::vec3 radiance(glm::vec3 direction) const;                  // environmentRadiance
    glm::vec3 specular(glm::vec3 direction, float roughness) const; // environmentSpecular
    glm::vec3 irradiance(glm::vec3 normal) const;                   // environmentIrradiance

    const std::vector<EnvironmentImage>& radianceMips() const { return radiance_; }
    const std::vector<EnvironmentImage>& specularMips() const { return specular_; }
    const EnvironmentImage& irradianceMap() const { return irradiance_; }

private:
    std::vector<EnvironmentImage> radiance_, specular_;
    EnvironmentImage irradiance_;
};

} // namespace glint::reference
