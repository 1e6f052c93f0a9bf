#include "io/png.h"

#include "core/error.h"

#include <algorithm>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace glint::io {

void writePng(const std::string& path, const Rgba8Image& image) {
    if (image.width == 0 || image.height == 0 ||
        image.pixels.size() != std::size_t(image.width) * image.height * 4)
        throw Error("writePng(" + path + "): image is empty or its pixel count does not match its size");
    if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                        int(image.width * 4)))
        throw Error("cannot write PNG '" + path + "' (does the folder exist and is it writable?)");
}

Rgba8Image sideBySide(const Rgba8Image& left, const Rgba8Image& right) {
    if (left.height != right.height)
        throw Error("sideBySide: images of different heights");
    Rgba8Image out;
    out.width = left.width + right.width;
    out.height = left.height;
    out.pixels.resize(std::size_t(out.width) * out.height * 4);
    for (uint32_t y = 0; y < out.height; ++y) {
        std::copy_n(left.at(0, y), left.width * 4, out.at(0, y));
        std::copy_n(right.at(0, y), right.width * 4, out.at(left.width, y));
    }
    return out;
}

Rgba8Image readPng(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data)
        throw Error("cannot read PNG '" + path +
                    "': " + (stbi_failure_reason() ? stbi_failure_reason() : "?"));
    Rgba8Image image;
    image.width = uint32_t(w);
    image.height = uint32_t(h);
    image.pixels.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

} // namespace glint::io
