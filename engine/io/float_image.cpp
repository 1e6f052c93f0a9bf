#include "io/float_image.h"

#include "core/error.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

namespace glint::io {
namespace {

static_assert(std::endian::native == std::endian::little, "PFM with scale -1 is little-endian");

} // namespace

void writePfm(const std::string& path, const FloatImage& image) {
    std::ofstream file(path, std::ios::binary);
    if (!file)
        throw Error("cannot write '" + path + "'");
    file << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
    for (uint32_t row = 0; row < image.height; ++row) { // PFM stores the bottom row first
        const glm::vec3* line = &image.pixels[std::size_t(image.height - 1 - row) * image.width];
        file.write(reinterpret_cast<const char*>(line), std::streamsize(sizeof(glm::vec3) * image.width));
    }
    if (!file)
        throw Error("writing '" + path + "' failed");
}

FloatImage readPfm(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw Error("cannot read '" + path + "'");
    std::string magic;
    long long width = 0, height = 0;
    double scale = 0.0;
    file >> magic >> width >> height >> scale;
    if (!file || magic != "PF")
        throw Error("'" + path + "' is not a colour PFM (expected a 'PF' header)");
    if (width <= 0 || height <= 0 || width > kMaxPfmSide || height > kMaxPfmSide)
        throw Error("'" + path + "': size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is out of range (1.." + std::to_string(kMaxPfmSide) + ")");
    if (scale >= 0.0)
        throw Error("'" + path + "': big-endian PFM (positive scale) is not supported");
    file.get(); // the single whitespace character that ends the header
    FloatImage image{uint32_t(width), uint32_t(height)};
    for (uint32_t row = 0; row < image.height; ++row) {
        glm::vec3* line = &image.pixels[std::size_t(image.height - 1 - row) * image.width];
        file.read(reinterpret_cast<char*>(line), std::streamsize(sizeof(glm::vec3) * image.width));
        if (!file)
            throw Error("'" + path + "' is truncated: row " + std::to_string(row) + " of " +
                        std::to_string(image.height) + " missing");
    }
    return image;
}

} // namespace glint::io
