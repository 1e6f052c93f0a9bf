#include "camera.h"

#include <algorithm>
#include <cmath>

namespace glint::view {
namespace {

constexpr float kTurnPerPixel = 0.005f;
constexpr float kZoomPerStep = 0.9f;
constexpr float kMaxPitch = 1.5f; // just under 90 degrees: the view matrix stays defined

glm::vec3 offsetFor(float yaw, float pitch, float distance) {
    return distance *
           glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

} // namespace

OrbitCamera::OrbitCamera(const scene::Camera& start) : start_(start) {
    reset();
}

void OrbitCamera::reset() {
    target_ = start_.target;
    const glm::vec3 offset = start_.position - start_.target;
    distance_ = std::max(glm::length(offset), 1e-3f);
    yaw_ = std::atan2(offset.x, offset.z);
    pitch_ = std::asin(std::clamp(offset.y / distance_, -1.0f, 1.0f));
}

void OrbitCamera::update(const CameraInput& in) {
    yaw_ -= in.dragX * kTurnPerPixel;
    pitch_ = std::clamp(pitch_ + in.dragY * kTurnPerPixel, -kMaxPitch, kMaxPitch);
    distance_ = std::clamp(distance_ * std::pow(kZoomPerStep, in.wheel), start_.nearPlane * 2.0f,
                           start_.farPlane * 0.5f);
    // Fly: move the target (and so the camera) in the view's frame, faster when further out.
    const glm::vec3 back = glm::normalize(offsetFor(yaw_, pitch_, 1.0f));
    const glm::vec3 forward = -back;
    const glm::vec3 right = glm::normalize(glm::cross(forward, start_.up));
    const float speed = distance_ * 0.8f * in.seconds;
    target_ += speed * (in.forward * forward + in.right * right + in.up * start_.up);
}

void OrbitCamera::orbit(float radians) {
    yaw_ += radians;
}

scene::Camera OrbitCamera::camera() const {
    scene::Camera c = start_;
    c.target = target_;
    c.position = target_ + offsetFor(yaw_, pitch_, distance_);
    return c;
}

} // namespace glint::view
