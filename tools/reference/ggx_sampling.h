#pragma once
// Importance sampling of GGX reflection: the distribution of visible normals (Heitz,
// "Sampling the GGX Distribution of Visible Normals", JCGT 2018), a Hammersley sequence
// rotated per pixel (Cranley-Patterson) so neighbouring pixels decorrelate, and Smith's
// masking term that weights each sample.
#include <cstdint>
#include <glm/glm.hpp>

namespace glint::reference {

// A half vector h around unit normal n for unit view direction v (pointing away from
// the surface), distributed as GGX's visible normals for `alpha` (= roughness^2).
glm::vec3 sampleVisibleNormal(glm::vec3 n, glm::vec3 v, float alpha, glm::vec2 u);

// Smith's G1 for GGX at cosine `nDotX` (the masking of one direction).
float smithG1(float nDotX, float alpha);

// Sample `index` of `count` in [0, 1)^2, rotated by `rotation` (in [0, 1)^2).
glm::vec2 hammersley(uint32_t index, uint32_t count, glm::vec2 rotation);

// A deterministic per-pixel rotation in [0, 1)^2.
glm::vec2 pixelRotation(uint32_t x, uint32_t y);

} // namespace glint::reference
