#pragma once
// Turns read-back GPU images into 8-bit RGBA for PNG files and image comparisons.
#include "gpu/readback.h"
#include "io/png.h"

namespace glint::io {

// UNORM/SRGB 8-bit formats are copied; float formats are clamped to [0,1] (no
// tonemapping: that is the Composite pass's job); one-channel formats become grey.
Rgba8Image toRgba8(const gpu::HostImage& image);

// Reads texel (x, y) as four floats, whatever the format (missing channels are 0, alpha 1).
void texelAsFloat4(const gpu::HostImage& image, uint32_t x, uint32_t y, float out[4]);

} // namespace glint::io
