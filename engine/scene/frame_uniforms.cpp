#include "scene/frame_uniforms.h"

namespace glint::scene {

FrameUniforms makeFrameUniforms(const Scene& scene, uint32_t width, uint32_t height) {
    FrameUniforms u{};
    u.view = scene.camera.view();
    u.projection = scene.camera.projection(float(width) / float(height));
    u.viewProjection = u.projection * u.view;
    u.inverseViewProjection = glm::inverse(u.viewProjection);
    u.inverseProjection = glm::inverse(u.projection);
    u.cameraPosition = glm::vec4(scene.camera.position, 1.0f);
    u.lightDirection = glm::vec4(glm::normalize(scene.light.direction), 0.0f);
    u.lightColor = glm::vec4(scene.light.color * scene.light.intensity, 1.0f);
    u.ambient = glm::vec4(scene.light.ambient, 1.0f);
    u.background = kBackgroundColor;
    u.viewport = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height));
    return u;
}

} // namespace glint::scene
