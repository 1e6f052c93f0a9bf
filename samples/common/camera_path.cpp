#include "camera_path.h"

#include <glm/gtc/matrix_transform.hpp>

namespace glint::samples {

std::optional<CameraPath> parseCameraPath(const std::string& name) {
    if (name == "static")
        return CameraPath::Static;
    if (name == "orbit")
        return CameraPath::Orbit;
    return std::nullopt;
}

scene::Camera cameraOnPath(const scene::Camera& start, CameraPath path, uint32_t frame) {
    scene::Camera camera = start;
    if (path == CameraPath::Orbit) {
        const float angle = glm::radians(kOrbitDegreesPerFrame * float(frame));
        const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
        camera.position = start.target + glm::vec3(turn * glm::vec4(start.position - start.target, 0.0f));
    }
    return camera;
}

} // namespace glint::samples
