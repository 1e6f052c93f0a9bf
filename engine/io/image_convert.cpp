#include "io/image_convert.h"

#include "core/error.h"
#include "gpu/format.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/packing.hpp>

namespace glint::io {

void texelAsFloat4(const gpu::HostImage& image, uint32_t x, uint32_t y, float out[4]) {
    const gpu::FormatInfo& info = gpu::formatInfo(image.format);
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    const uint8_t* p = image.texel<uint8_t>(x, y);
    for (uint32_t c = 0; c < info.channels; ++c) {
        switch (image.format) {
        case VK_FORMAT_R8_UNORM:
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
            out[c] = p[c] / 255.0f;
            break;
        case VK_FORMAT_B8G8R8A8_UNORM:
            out[c] = p[c == 3 ? 3 : 2 - c] / 255.0f;
            break;
        case VK_FORMAT_R16_SFLOAT:
        case VK_FORMAT_R16G16_SFLOAT:
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            out[c] = glm::unpackHalf1x16(reinterpret_cast<const uint16_t*>(p)[c]);
            break;
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R32G32_SFLOAT:
        case VK_FORMAT_R32G32B32A32_SFLOAT:
        case VK_FORMAT_D32_SFLOAT:
            out[c] = reinterpret_cast<const float*>(p)[c];
            break;
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_R32G32B32A32_UINT:
            out[c] = float(reinterpret_cast<const uint32_t*>(p)[c]);
            break;
        default:
            throw Error(std::string("cannot convert images of format ") + std::string(info.name));
        }
    }
}

Rgba8Image toRgba8(const gpu::HostImage& image) {
    Rgba8Image out;
    out.width = image.width;
    out.height = image.height;
    out.pixels.resize(std::size_t(image.width) * image.height * 4);
    const bool grey = gpu::formatInfo(image.format).channels == 1;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            float v[4];
            texelAsFloat4(image, x, y, v);
            if (grey)
                v[1] = v[2] = v[0];
            uint8_t* dst = out.at(x, y);
            for (int c = 0; c < 4; ++c)
                dst[c] =
                    uint8_t(std::lround(std::clamp(std::isfinite(v[c]) ? v[c] : 0.0f, 0.0f, 1.0f) * 255.0f));
        }
    return out;
}

} // namespace glint::io
