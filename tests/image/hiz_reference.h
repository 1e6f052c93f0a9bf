#pragma once
// CPU references for the Hi-Z pyramid (the 2-or-3-texel min reduction) and the Hi-Z
// tracer, for tests and for debugging single rays.
#include "gpu/readback.h"
#include "scene/frame_uniforms.h"
#include "ssr/ssr_settings.h"
#include "ssr_reference.h"

#include <vector>

namespace glint::testing {

struct FloatImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> texels;
    float at(uint32_t x, uint32_t y) const { return texels[std::size_t(y) * width + x]; }
};

FloatImage fromHost(const gpu::HostImage& image); // first channel
std::vector<FloatImage> buildPyramid(const FloatImage& depth);

std::vector<ReferenceHit> traceHiZReference(const std::vector<FloatImage>& pyramid,
                                            const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                            const scene::FrameUniforms& frame,
                                            const passes::SsrSettings& settings, int debugX = -1,
                                            int debugY = -1);

} // namespace glint::testing
