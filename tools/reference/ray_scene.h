#pragma once
// The scene as Embree sees it: every instance's triangles in world space, with the
// per-vertex normals and uvs the raster passes interpolate, and the materials evaluated
// at a hit exactly as scene_surface.glsl does (base colour x sRGB texture, per-tile
// roughness variation, two-sided normals facing the ray). Independent of Vulkan.
#include "scene/scene.h"
#include "shading_model.h"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>
#include <vector>

namespace glint::reference {

struct RayHit {
    bool hit = false;
    float distance = 0.0f;
    SurfacePoint surface;        // normal faces the ray's origin
    glm::vec3 geometricNormal{}; // unit, facing the ray's origin
    uint32_t material = 0;
    bool reflective = false; // the material's reflection mask
};

class RayScene {
public:
    explicit RayScene(const scene::Scene& scene); // throws glint::Error naming the problem
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    // Closest hit along origin + t * direction, t in (tNear, tFar). Thread-safe.
    RayHit intersect(glm::vec3 origin, glm::vec3 direction, float tNear, float tFar) const;

    const scene::Scene& scene() const { return scene_; }

private:
    struct Geometry {
        std::vector<glm::vec3> normals; // world space, per vertex
        std::vector<glm::vec2> uvs;
        std::vector<uint32_t> indices;
        uint32_t material = 0;
    };
    glm::vec3 albedoAt(const scene::Material& m, glm::vec2 uv) const;

    const scene::Scene& scene_;
    RTCDevice device_ = nullptr;
    RTCScene rtcScene_ = nullptr;
    std::vector<Geometry> geometries_; // by Embree geometry id
};

// scene_surface.glsl's sceneRoughness: the material's roughness with its per-tile offset.
float roughnessAt(const scene::Material& material, glm::vec3 worldPosition);

} // namespace glint::reference
