#pragma once
// The per-frame constants every scene pass reads (std140; mirrors
// shaders/include/frame_uniforms.glsl). Written by the host into an Upload buffer that
// the frame imports into the render graph.
#include "scene/scene.h"

#include <glm/glm.hpp>

namespace glint::scene {

struct FrameUniforms {
    glm::mat4 view;
    glm::mat4 projection;
    glm::mat4 viewProjection;
    glm::mat4 inverseViewProjection;
    glm::mat4 inverseProjection;
    glm::vec4 cameraPosition;
    glm::vec4 lightDirection; // xyz: the way light travels (normalized)
    glm::vec4 lightColor;     // rgb: color * intensity
    glm::vec4 ambient;
    glm::vec4 background; // linear HDR color of pixels no geometry covers
    glm::vec4 viewport;   // width, height, 1/width, 1/height
};

FrameUniforms makeFrameUniforms(const Scene& scene, uint32_t width, uint32_t height);

// The color of empty pixels, identical in the deferred and forward pipelines.
constexpr glm::vec4 kBackgroundColor{0.05f, 0.06f, 0.08f, 1.0f};

} // namespace glint::scene
