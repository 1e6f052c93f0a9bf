#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace glint::io {

// 8-bit RGBA pixels, rows top to bottom.
struct Rgba8Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels; // width * height * 4

    uint8_t* at(uint32_t x, uint32_t y) { return pixels.data() + (std::size_t(y) * width + x) * 4; }
    const uint8_t* at(uint32_t x, uint32_t y) const {
        return pixels.data() + (std::size_t(y) * width + x) * 4;
    }
};

// The two images next to each other (left | right), heights must match.
Rgba8Image sideBySide(const Rgba8Image& left, const Rgba8Image& right);

// Both throw glint::Error naming the file on failure.
void writePng(const std::string& path, const Rgba8Image& image);
Rgba8Image readPng(const std::string& path);

} // namespace glint::io
