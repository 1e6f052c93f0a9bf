#pragma once
// A CPU reference of the article's linear tracer: plain C++ and GLM, the same algorithm as
// shaders/include/ssr_*.glsl, run on read-back depth and normal+mask images.
#include "gpu/readback.h"
#include "scene/frame_uniforms.h"
#include "ssr/ssr_pass.h"

#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace glint::testing {

struct ReferenceHit {
    passes::SsrStatus status = passes::SsrStatus::NotReflective;
    glm::vec2 uv{0.0f}; // texture-space hit position (status Hit)
};

// computePositionAndReflection (shaders/include/ssr_common.glsl) on the CPU; nullopt for
// non-reflective pixels.
struct ReferenceRay {
    glm::vec3 position;  // texture space
    glm::vec3 direction; // texture space
    float maxDistance;
};
std::optional<ReferenceRay> referenceRay(const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                         const scene::FrameUniforms& frame, uint32_t x, uint32_t y);

std::vector<ReferenceHit> traceReference(const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                         const scene::FrameUniforms& frame,
                                         const passes::SsrSettings& settings);

struct HitComparison {
    std::size_t reflective = 0; // pixels either side traced or found reflective
    std::size_t agreeing = 0;   // same status, and for hits within `pixels` in x and y
    std::size_t statusMismatch = 0;
    std::size_t positionMismatch = 0;
    double agreement() const { return reflective ? double(agreeing) / double(reflective) : 1.0; }
};

// GPU hits come from SsrPass::Outputs::hits (x, y: uv; z: status).
HitComparison compareHits(const std::vector<ReferenceHit>& reference, const gpu::HostImage& gpuHits,
                          float pixels);

} // namespace glint::testing
