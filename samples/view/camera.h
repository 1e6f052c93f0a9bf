#pragma once
// The viewer's camera: orbit around a target (mouse drag turns, wheel zooms) and fly
// keys that move camera and target together (WASD along the view, Q/E down/up). It
// starts from, and can be reset to, the scene's own camera.
#include "scene/scene.h"

namespace glint::view {

struct CameraInput {
    float dragX = 0.0f; // pixels the mouse moved with the left button held
    float dragY = 0.0f;
    float wheel = 0.0f;   // scroll steps (positive: closer)
    float forward = 0.0f; // -1..1 (S..W)
    float right = 0.0f;   // -1..1 (A..D)
    float up = 0.0f;      // -1..1 (Q..E)
    float seconds = 0.0f; // since the last frame
};

class OrbitCamera {
public:
    explicit OrbitCamera(const scene::Camera& start);

    void reset();
    void update(const CameraInput& input);
    // Turns around the target by `radians` (the --orbit animation).
    void orbit(float radians);
    scene::Camera camera() const;

    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    float distance() const { return distance_; }

private:
    scene::Camera start_;
    glm::vec3 target_{0.0f};
    float distance_ = 1.0f;
    float yaw_ = 0.0f;   // around +y, radians
    float pitch_ = 0.0f; // above the horizon, radians
};

} // namespace glint::view
