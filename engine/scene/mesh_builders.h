#pragma once
// Procedural meshes with outward normals, UVs and counter-clockwise front faces.
#include "scene/scene.h"

namespace glint::scene {

Mesh makeBox(glm::vec3 halfExtent, uint32_t material);
Mesh makeCylinder(float radius, float height, uint32_t segments, uint32_t material); // base at y=0
Mesh makeSphere(float radius, uint32_t rings, uint32_t segments, uint32_t material);
Mesh makePlane(float halfSize, uint32_t material);                     // y=0, facing +y
Mesh makePyramid(glm::vec3 halfBase, float height, uint32_t material); // base at y=0

} // namespace glint::scene
