#include "ssr/ssr_camera.h"

#include "core/error.h"

#include <cmath>

namespace glint::passes {

glm::mat4 standardDepthProjection(const glm::mat4& projection, DepthConvention depth) {
    if (depth != DepthConvention::Reversed)
        return projection;
    // Clip-space z' = w - z turns reversed depth (z/w) into 1 - z/w, the standard one.
    glm::mat4 flip(1.0f);
    flip[2][2] = -1.0f; // column 2, row 2
    flip[3][2] = 1.0f;  // column 3 (w), row 2 (z)
    return flip * projection;
}

bool cameraJumped(const glm::mat4& previousView, const glm::mat4& view, float maxDistance,
                  float maxAngleDegrees) {
    const glm::vec3 before = glm::inverse(previousView)[3];
    const glm::vec3 after = glm::inverse(view)[3];
    if (!(glm::length(after - before) <= maxDistance)) // NaN counts as a jump
        return true;
    // The rotation between the two cameras: the angle between their forward axes (row 2 of
    // the view matrix is the camera's backward axis in world space).
    const glm::vec3 forwardBefore{previousView[0][2], previousView[1][2], previousView[2][2]};
    const glm::vec3 forwardAfter{view[0][2], view[1][2], view[2][2]};
    const float cosine = glm::dot(glm::normalize(forwardBefore), glm::normalize(forwardAfter));
    return !(cosine >= std::cos(glm::radians(maxAngleDegrees)));
}

SsrCameraUniforms ssrCameraUniforms(const SsrCamera& camera) {
    if (camera.width == 0 || camera.height == 0)
        throw Error("SSR pass: SsrCamera needs the viewport size (width and height are 0)");
    const glm::mat4 projection = standardDepthProjection(camera.projection, camera.depth);
    SsrCameraUniforms u;
    u.view = camera.view;
    u.projection = projection;
    u.inverseProjection = glm::inverse(projection);
    u.viewProjection = projection * camera.view;
    u.inverseViewProjection = glm::inverse(u.viewProjection);
    u.cameraPosition = glm::inverse(camera.view)[3];
    u.lightDirection = camera.lightDirection;
    u.lightColor = camera.lightColor;
    u.ambient = glm::vec4(0.0f);
    u.background = glm::vec4(0.0f);
    const float w = float(camera.width), h = float(camera.height);
    u.viewport = {w, h, 1.0f / w, 1.0f / h};
    return u;
}

} // namespace glint::passes
