#pragma once
// Linear float RGB images and their file format, PFM (Portable Float Map: a text header
// "PF\n<w> <h>\n-1.0\n", then little-endian float RGB rows from the bottom up). Lossless,
// so the ray-traced reference and the comparison read back exactly what was computed.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace glint::io {

struct FloatImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<glm::vec3> pixels; // rows top to bottom

    FloatImage() = default;
    FloatImage(uint32_t w, uint32_t h) : width(w), height(h), pixels(std::size_t(w) * h, glm::vec3(0.0f)) {}
    glm::vec3& at(uint32_t x, uint32_t y) { return pixels[std::size_t(y) * width + x]; }
    const glm::vec3& at(uint32_t x, uint32_t y) const { return pixels[std::size_t(y) * width + x]; }
};

// Both throw glint::Error naming the file (unreadable, not a colour PFM, truncated,
// a size beyond kMaxPfmSide, non-finite values are kept as they are).
void writePfm(const std::string& path, const FloatImage& image);
FloatImage readPfm(const std::string& path);

constexpr uint32_t kMaxPfmSide = 16384;

} // namespace glint::io
