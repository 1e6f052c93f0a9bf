#include "scene/builtin_scenes.h"

#include "scene/mesh_builders.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

Scene makeTempleScene() {
    Scene s;
    s.name = "temple";
    enum : uint32_t { kFloor, kStone, kRoof, kSphere };
    // Every material may be traced; SsrSettings::maxRoughness decides which are.
    s.materials = {
        // Polished dark stone: a dielectric (F0 0.04), slabs of 1.5 units worn to
        // roughness 0.12 +- 0.08.
        {"floor", {0.10f, 0.10f, 0.11f, 1.0f}, -1, 0.0f, 0.12f, 1.0f, 0.08f, 1.5f},
        {"stone", {0.78f, 0.72f, 0.62f, 1.0f}, -1, 0.0f, 0.85f, 1.0f}, // weathered limestone
        {"roof", {0.55f, 0.22f, 0.16f, 1.0f}, -1, 0.0f, 0.7f, 1.0f},   // terracotta
        {"sphere", {1.0f, 0.78f, 0.34f, 1.0f}, -1, 1.0f, 0.18f, 1.0f}, // polished gold (F0 = base colour)
    };
    auto add = [&](Mesh mesh, glm::mat4 transform) {
        s.meshes.push_back(std::move(mesh));
        s.instances.push_back({static_cast<uint32_t>(s.meshes.size() - 1), transform});
    };
    const glm::mat4 I(1.0f);
    const glm::vec3 templeCenter(-0.6f, 0.0f, -2.0f);
    add(makePlane(30.0f, kFloor), I);
    // Stepped base: three slabs, each smaller and higher.
    const float stepHeight = 0.18f;
    for (int i = 0; i < 3; ++i) {
        const float half = 2.4f - 0.3f * float(i);
        add(makeBox({half, stepHeight * 0.5f, half * 0.8f}, kStone),
            glm::translate(I, templeCenter + glm::vec3(0, stepHeight * (float(i) + 0.5f), 0)));
    }
    const float baseTop = stepHeight * 3.0f;
    // A ring of columns.
    const int columns = 10;
    const float columnHeight = 2.2f;
    for (int i = 0; i < columns; ++i) {
        const float a = float(i) / float(columns) * glm::two_pi<float>();
        const glm::vec3 p = templeCenter + glm::vec3(std::sin(a) * 1.6f, baseTop, std::cos(a) * 1.25f);
        add(makeCylinder(0.14f, columnHeight, 20, kStone), glm::translate(I, p));
    }
    // Roof: an entablature slab and a low pyramid.
    const float roofBase = baseTop + columnHeight;
    add(makeBox({2.05f, 0.12f, 1.7f}, kStone),
        glm::translate(I, templeCenter + glm::vec3(0, roofBase + 0.12f, 0)));
    add(makePyramid({2.1f, 0, 1.75f}, 0.8f, kRoof),
        glm::translate(I, templeCenter + glm::vec3(0, roofBase + 0.24f, 0)));
    // The sphere, in front and to the right, resting on the floor.
    add(makeSphere(0.9f, 32, 64, kSphere), glm::translate(I, glm::vec3(2.3f, 0.9f, 0.9f)));

    s.camera.position = {0.4f, 2.6f, 8.5f};
    s.camera.target = {0.2f, 1.0f, -0.6f};
    s.camera.verticalFov = glm::radians(45.0f);
    s.camera.nearPlane = 0.1f;
    s.camera.farPlane = 100.0f;
    s.light.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, -0.35f));
    return s;
}

} // namespace glint::scene
