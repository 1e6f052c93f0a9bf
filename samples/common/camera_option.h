#pragma once
// --camera x,y,z:tx,ty,tz: place the camera at a position, looking at a target. Kept in
// its own file so the rest of option parsing can change without touching it.
#include "scene/scene.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace glint::samples {

struct CameraPlacement {
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f};
};

// nullopt for anything but six finite numbers in that form, or position == target.
std::optional<CameraPlacement> parseCameraPlacement(const std::string& text);

// The scene's camera with the placement's position and target (fov, planes and up kept).
void placeCamera(scene::Scene& scene, const CameraPlacement& placement);

} // namespace glint::samples
