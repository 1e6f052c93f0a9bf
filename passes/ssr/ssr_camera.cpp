#include "ssr/ssr_camera.h"

#include "core/error.h"

namespace glint::passes {

SsrCameraUniforms ssrCameraUniforms(const SsrCamera& camera) {
    if (camera.width == 0 || camera.height == 0)
        throw Error("SSR pass: SsrCamera needs the viewport size (width and height are 0)");
    glm::mat4 projection = camera.projection;
    if (camera.depth == DepthConvention::Reversed) {
        // Clip-space z' = w - z turns reversed depth (z/w) into 1 - z/w, the standard one.
        glm::mat4 flip(1.0f);
        flip[2][2] = -1.0f; // column 2, row 2
        flip[3][2] = 1.0f;  // column 3 (w), row 2 (z)
        projection = flip * projection;
    }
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
