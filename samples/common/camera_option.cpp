#include "camera_option.h"

#include <cmath>
#include <cstdlib>

namespace glint::samples {
namespace {

// Three comma-separated finite numbers, the whole of `text`.
std::optional<glm::vec3> parseVec3(const std::string& text) {
    glm::vec3 v;
    const char* p = text.c_str();
    for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        v[i] = std::strtof(p, &end);
        if (end == p || !std::isfinite(v[i]))
            return std::nullopt;
        p = end;
        if (i < 2) {
            if (*p != ',')
                return std::nullopt;
            ++p;
        }
    }
    if (*p != '\0')
        return std::nullopt;
    return v;
}

} // namespace

std::optional<CameraPlacement> parseCameraPlacement(const std::string& text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        return std::nullopt;
    const auto position = parseVec3(text.substr(0, colon));
    const auto target = parseVec3(text.substr(colon + 1));
    if (!position || !target || *position == *target)
        return std::nullopt;
    return CameraPlacement{*position, *target};
}

void placeCamera(scene::Scene& scene, const CameraPlacement& placement) {
    scene.camera.position = placement.position;
    scene.camera.target = placement.target;
    // lookAt degenerates when looking along `up`: pick another up for a vertical view.
    const glm::vec3 forward = glm::normalize(placement.target - placement.position);
    if (std::abs(glm::dot(forward, glm::normalize(scene.camera.up))) > 0.999f)
        scene.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
}

} // namespace glint::samples
