#pragma once
// --camera-path: how the camera moves over --frames N, so temporal effects (glossy SSR's
// accumulation) see a moving camera. static: every frame the same; orbit: the camera
// circles the target about the vertical axis, kOrbitDegreesPerFrame each frame.
#include "scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace glint::samples {

enum class CameraPath { Static, Orbit };

constexpr float kOrbitDegreesPerFrame = 0.5f;

std::optional<CameraPath> parseCameraPath(const std::string& name);

// The camera of frame `frame` along the path from `start`.
scene::Camera cameraOnPath(const scene::Camera& start, CameraPath path, uint32_t frame);

} // namespace glint::samples
