#pragma once
// What SSR needs to know about the camera, in glint's passes' own terms (no scene types):
// a host renderer fills it from its camera. Matrices are column-major (glm), map view
// space to Vulkan clip space (y down, depth in [0,1]) and are the ones that rasterized
// the depth buffer SSR reads.
#include "common/depth_input.h"

#include <cstdint>
#include <glm/glm.hpp>

namespace glint::passes {

struct SsrCamera {
    glm::mat4 view{1.0f};       // world -> view (normals in the normal/mask target are world space)
    glm::mat4 projection{1.0f}; // view -> clip
    uint32_t width = 0;         // the viewport SSR traces, in pixels (the depth buffer's size)
    uint32_t height = 0;
    DepthConvention depth = DepthConvention::Standard;
    // The sun of the procedural environment (environment.glsl), which SSR evaluates twice:
    // the trace returns it for misses and the composite subtracts the environment term the
    // shading added. It must be the light the scene was shaded with; zero light when not set.
    // With SsrPass::Inputs::environment set the composite uses that map instead (the trace has
    // no map binding: its miss colour stays the procedural sky's).
    // (Shading's ambient and background colour are no SSR input: no SSR shader reads them.)
    glm::vec4 lightDirection{0.0f, -1.0f, 0.0f, 0.0f}; // xyz: the way light travels
    glm::vec4 lightColor{0.0f};
    // Glossy reflections (SsrSettings::glossy): the previous frame's matrices for temporal
    // reprojection (hasPrevious false, e.g. the first frame or after a cut: the history is
    // reset) and the frame's index into the ray-sample sequence.
    glm::mat4 previousView{1.0f};
    glm::mat4 previousProjection{1.0f};
    bool hasPrevious = false;
    uint32_t frameIndex = 0;
};

// The same projection in the standard depth convention (reversed-Z flipped, z' = w - z).
glm::mat4 standardDepthProjection(const glm::mat4& projection, DepthConvention depth);

// True when the camera moved farther than maxDistance (world units) or turned more than
// maxAngleDegrees between two view matrices: a cut, whose history must not be reprojected.
bool cameraJumped(const glm::mat4& previousView, const glm::mat4& view, float maxDistance,
                  float maxAngleDegrees);

// The uniform block the SSR shaders read (std140, the layout of
// shaders/include/frame_uniforms.glsl, so SSR shares its includes with the scene passes).
// Always in the standard depth convention: a reversed-Z camera's projection is flipped
// here (z' = w - z) and its depth buffer converted by the SSR pass, so the tracers compare
// depths one way only.
struct SsrCameraUniforms {
    glm::mat4 view;
    glm::mat4 projection;
    glm::mat4 viewProjection;
    glm::mat4 inverseViewProjection;
    glm::mat4 inverseProjection;
    glm::vec4 cameraPosition;
    glm::vec4 lightDirection;
    glm::vec4 lightColor;
    glm::vec4 ambient;    // unused by SSR, zero
    glm::vec4 background; // unused by SSR, zero
    glm::vec4 viewport;   // width, height, 1/width, 1/height
};

SsrCameraUniforms ssrCameraUniforms(const SsrCamera& camera);

} // namespace glint::passes
