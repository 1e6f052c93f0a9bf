#include "scene/builtin_scenes.h"

#include "scene/mesh_builders.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

Scene makeTempleScene() {
    Scene s;
    s.name = "temple";
    enum : uint32_t { kFloor, kStone, kRoof, kSphere };
    s.materials = {
        {"floor", {0.07f, 0.075f, 0.085f, 1.0f}, -1, 0.0f, 0.3f, 1.0f},
        {"stone", {0.78f, 0.72f, 0.62f, 1.0f}, -1, 0.0f, 0.85f, 0.0f},
        {"roof", {0.55f, 0.22f, 0.16f, 1.0f}, -1, 0.0f, 0.7f, 0.0f},
        {"sphere", {0.85f, 0.75f, 0.35f, 1.0f}, -1, 1.0f, 0.3f, 1.0f},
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
