#include "scene/scene.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace glint::scene {

glm::mat4 Camera::view() const {
    return glm::lookAt(position, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    glm::mat4 p = glm::perspectiveRH_ZO(verticalFov, aspect, nearPlane, farPlane);
    p[1][1] *= -1.0f; // Vulkan's framebuffer y points down
    return p;
}

Bounds Scene::bounds() const {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    bool any = false;
    for (const Instance& inst : instances)
        for (const Vertex& v : meshes[inst.mesh].vertices) {
            const glm::vec3 p = glm::vec3(inst.transform * glm::vec4(v.position, 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            any = true;
        }
    return any ? Bounds{lo, hi} : Bounds{};
}

Camera frameBounds(const Bounds& b) {
    Camera c;
    const glm::vec3 center = (b.min + b.max) * 0.5f;
    const float radius = std::max(glm::length(b.max - b.min) * 0.5f, 1e-3f);
    const float distance = radius / std::sin(c.verticalFov * 0.5f);
    c.target = center;
    c.position = center + glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f)) * distance;
    c.nearPlane = std::max(distance - radius * 1.5f, distance * 0.01f);
    c.farPlane = distance + radius * 1.5f;
    return c;
}

} // namespace glint::scene
