#include "scene/mesh_builders.h"

#include <glm/gtc/constants.hpp>

namespace glint::scene {
namespace {

void addQuad(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n, glm::vec2 uvScale) {
    const auto base = static_cast<uint32_t>(m.vertices.size());
    m.vertices.push_back({a, n, {0, 0}});
    m.vertices.push_back({b, n, {uvScale.x, 0}});
    m.vertices.push_back({c, n, {uvScale.x, uvScale.y}});
    m.vertices.push_back({d, n, {0, uvScale.y}});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

} // namespace

Mesh makeBox(glm::vec3 h, uint32_t material) {
    Mesh m;
    m.name = "box";
    m.material = material;
    const glm::vec2 uv(1.0f);
    addQuad(m, {-h.x, -h.y, h.z}, {h.x, -h.y, h.z}, {h.x, h.y, h.z}, {-h.x, h.y, h.z}, {0, 0, 1}, uv);
    addQuad(m, {h.x, -h.y, -h.z}, {-h.x, -h.y, -h.z}, {-h.x, h.y, -h.z}, {h.x, h.y, -h.z}, {0, 0, -1}, uv);
    addQuad(m, {h.x, -h.y, h.z}, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z}, {h.x, h.y, h.z}, {1, 0, 0}, uv);
    addQuad(m, {-h.x, -h.y, -h.z}, {-h.x, -h.y, h.z}, {-h.x, h.y, h.z}, {-h.x, h.y, -h.z}, {-1, 0, 0}, uv);
    addQuad(m, {-h.x, h.y, h.z}, {h.x, h.y, h.z}, {h.x, h.y, -h.z}, {-h.x, h.y, -h.z}, {0, 1, 0}, uv);
    addQuad(m, {-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, -h.y, h.z}, {-h.x, -h.y, h.z}, {0, -1, 0}, uv);
    return m;
}

Mesh makeCylinder(float radius, float height, uint32_t segments, uint32_t material) {
    Mesh m;
    m.name = "cylinder";
    m.material = material;
    for (uint32_t i = 0; i <= segments; ++i) {
        const float t = float(i) / float(segments);
        const float a = t * glm::two_pi<float>();
        const glm::vec3 n(std::sin(a), 0.0f, std::cos(a));
        m.vertices.push_back({n * radius, n, {t, 0.0f}});
        m.vertices.push_back({n * radius + glm::vec3(0, height, 0), n, {t, 1.0f}});
    }
    for (uint32_t i = 0; i < segments; ++i) {
        const uint32_t b = i * 2;
        m.indices.insert(m.indices.end(), {b, b + 2, b + 3, b, b + 3, b + 1});
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = cap ? height : 0.0f;
        const glm::vec3 n(0, cap ? 1.0f : -1.0f, 0);
        const auto center = static_cast<uint32_t>(m.vertices.size());
        m.vertices.push_back({{0, y, 0}, n, {0.5f, 0.5f}});
        for (uint32_t i = 0; i <= segments; ++i) {
            const float a = float(i) / float(segments) * glm::two_pi<float>();
            m.vertices.push_back({{std::sin(a) * radius, y, std::cos(a) * radius}, n, {0.5f, 0.5f}});
        }
        for (uint32_t i = 0; i < segments; ++i) {
            if (cap)
                m.indices.insert(m.indices.end(), {center, center + 1 + i, center + 2 + i});
            else
                m.indices.insert(m.indices.end(), {center, center + 2 + i, center + 1 + i});
        }
    }
    return m;
}

Mesh makeSphere(float radius, uint32_t rings, uint32_t segments, uint32_t material) {
    Mesh m;
    m.name = "sphere";
    m.material = material;
    for (uint32_t r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float phi = v * glm::pi<float>();
        for (uint32_t s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments);
            const float theta = u * glm::two_pi<float>();
            const glm::vec3 n(std::sin(phi) * std::sin(theta), std::cos(phi),
                              std::sin(phi) * std::cos(theta));
            m.vertices.push_back({n * radius, n, {u, v}});
        }
    }
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            const uint32_t a = r * (segments + 1) + s;
            const uint32_t b = a + segments + 1;
            m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    return m;
}

Mesh makePlane(float h, uint32_t material) {
    Mesh m;
    m.name = "plane";
    m.material = material;
    addQuad(m, {-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}, {0, 1, 0}, glm::vec2(h));
    return m;
}

Mesh makePyramid(glm::vec3 hb, float height, uint32_t material) {
    Mesh m;
    m.name = "pyramid";
    m.material = material;
    const glm::vec3 apex(0, height, 0);
    const glm::vec3 corners[4] = {{-hb.x, 0, hb.z}, {hb.x, 0, hb.z}, {hb.x, 0, -hb.z}, {-hb.x, 0, -hb.z}};
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 a = corners[i], b = corners[(i + 1) % 4];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, apex - a));
        const auto base = static_cast<uint32_t>(m.vertices.size());
        m.vertices.push_back({a, n, {0, 0}});
        m.vertices.push_back({b, n, {1, 0}});
        m.vertices.push_back({apex, n, {0.5f, 1}});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
    addQuad(m, corners[3], corners[2], corners[1], corners[0], {0, -1, 0}, glm::vec2(1));
    return m;
}

} // namespace glint::scene
