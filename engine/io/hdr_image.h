#pragma once
// Radiance .hdr (RGBE) images: the file format of HDR environment maps. Reading follows
// docs/SECURITY.md: every size is checked against caps and against the bytes actually
// present before anything is allocated, every run-length count against the scanline, and
// every failure is a glint::Error naming the file and the problem.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace glint::io {

// Linear RGB radiance, rows top to bottom (the file's "-Y H +X W" order).
struct HdrImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgb; // width * height * 3

    const float* at(uint32_t x, uint32_t y) const { return rgb.data() + (std::size_t(y) * width + x) * 3; }
    float* at(uint32_t x, uint32_t y) { return rgb.data() + (std::size_t(y) * width + x) * 3; }
};

// Caps on what a file may ask for (16384 is the most common maxImageDimension2D; 8192x4096
// is the largest common environment map: 32 Mi pixels, 384 MiB as float RGB).
inline constexpr uint32_t kMaxHdrSide = 16384;
inline constexpr uint64_t kMaxHdrPixels = 8192ull * 4096ull;
inline constexpr std::size_t kMaxHdrHeaderBytes = 64 * 1024;

// Decodes a whole .hdr file held in memory; `name` labels errors ("environment 'sky.hdr': ...").
HdrImage decodeHdr(std::span<const uint8_t> bytes, const std::string& name);
// Reads and decodes a regular file.
HdrImage readHdr(const std::string& path);

// Encodes with the scanline run-length format for widths 8..32767 (flat RGBE otherwise).
// Values are clamped to [0, 1e30]; non-finite values are errors.
std::vector<uint8_t> encodeHdr(const HdrImage& image);
void writeHdr(const std::string& path, const HdrImage& image);

} // namespace glint::io
