#pragma once
// The ray-traced reference for SSR: for every pixel of a camera, the true specular
// reflection term, traced in the whole scene (off-screen and hidden geometry included)
// and shaded with glint's own model (shading_model.h).
//
// `reflection` is the incoming radiance the environment's specular term stands for,
// the quantity SSR's reflection image estimates and its composite multiplies by the
// split-sum weight: for a mirror, the radiance along the reflected ray; for GGX, the
// lobe average sum(G1(l) L(l)) / sum(G1(l)) over visible-normal samples (Fresnel is
// in the split-sum weight, `specularWeight`). `shaded` is the full image with the
// environment's specular term replaced by specularWeight x reflection.
#include "environment_lighting.h"
#include "io/float_image.h"
#include "ray_scene.h"
#include "scene/frame_uniforms.h"

#include <cstdint>
#include <vector>

namespace glint::reference {

enum class ReflectionModel : uint8_t {
    Mirror, // one ray along reflect(-v, n)
    Ggx,    // Monte Carlo over the GGX lobe of the surface's roughness
};

// What a screen-space tracer can know about a pixel's reflection, decided by the mirror
// ray: its true hit seen in the main view, the sky, or neither.
enum class ReflectionTruth : uint8_t {
    Background, // the camera ray misses the scene: no reflection
    Visible,    // the reflected ray hits a point the main view shows in its pixels (same side facing)
    Sky,        // the reflected ray leaves the scene
    OffScreen,  // the hit point projects outside the view or behind the camera
    Occluded,   // on screen, but the main view's pixel there shows another surface (hidden, other side,
                // sub-pixel)
};

const char* truthName(ReflectionTruth t);

struct ReferenceSettings {
    ReflectionModel model = ReflectionModel::Mirror;
    uint32_t samples = 256; // GGX samples per pixel (Mirror: always 1)
    uint32_t threads = 0;   // 0: std::thread::hardware_concurrency()
    const EnvironmentLighting* environment =
        nullptr; // an HDR map (--environment); nullptr: the procedural sky
};

struct ReferenceFrame {
    uint32_t width = 0, height = 0;
    io::FloatImage reflection, specularWeight, shaded;
    std::vector<ReflectionTruth> truth;
    std::vector<glm::vec3> position;  // the camera ray's hit (to match a raster view's pixels)
    std::vector<glm::vec2> truePixel; // where the mirror ray's hit projects in the main view (pixels)
    std::vector<float> roughness;     // the surface's, as the G-buffer stores it
    std::vector<uint8_t> reflective;  // the material's reflection mask

    std::size_t index(uint32_t x, uint32_t y) const { return std::size_t(y) * width + x; }
};

// `u` gives camera and light (scene::makeFrameUniforms for the same size).
ReferenceFrame renderReference(const RayScene& scene, const scene::FrameUniforms& u,
                               const ReferenceSettings& settings);

} // namespace glint::reference
