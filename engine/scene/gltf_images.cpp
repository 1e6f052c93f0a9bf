#include "scene/gltf_images.h"

#include "scene/gltf_limits.h"

#include <cstring>
#include <stb/stb_image.h>

namespace glint::scene::gltf {
namespace {

bool isPng(const unsigned char* b, int size) {
    return size >= 8 && std::memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0;
}
bool isJpeg(const unsigned char* b, int size) {
    return size >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

// tinygltf computes `&buffer.data[view.byteOffset]` and `byteLength` without checking either.
bool viewInsideBuffer(const tinygltf::Model& model, const tinygltf::Image& image, std::string& problem) {
    if (image.bufferView < 0)
        return true;
    const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(image.bufferView));
    const tinygltf::Buffer& buffer = model.buffers.at(static_cast<std::size_t>(view.buffer));
    std::size_t end = 0;
    if (__builtin_add_overflow(view.byteOffset, view.byteLength, &end) || end > buffer.data.size() ||
        view.byteLength == 0) {
        problem = "its bufferView " + std::to_string(image.bufferView) + " (offset " +
                  std::to_string(view.byteOffset) + ", " + std::to_string(view.byteLength) +
                  " bytes) is not inside buffer " + std::to_string(view.buffer) + " (" +
                  std::to_string(buffer.data.size()) + " bytes)";
        return false;
    }
    return true;
}

// The PNG header's own dimensions: stb_image refuses large PNGs with a vague "unknown image type".
bool pngSize(const unsigned char* b, int size, int& w, int& h) {
    if (size < 24 || std::memcmp(b + 12, "IHDR", 4) != 0)
        return false;
    const auto be32 = [&](int at) {
        return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 |
               b[at + 3];
    };
    if (be32(16) > 0x7FFFFFFFu || be32(20) > 0x7FFFFFFFu)
        return false;
    w = int(be32(16));
    h = int(be32(20));
    return true;
}

} // namespace

bool decodeImage(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
    auto& ctx = *static_cast<ImageLoadContext*>(user);
    const std::string name =
        "image " + std::to_string(index) + (image->name.empty() ? "" : " '" + image->name + "'");
    std::string problem;
    if (!viewInsideBuffer(*ctx.model, *image, problem)) {
        *err += name + ": " + problem + "\n";
        return false;
    }
    if (size <= 0 || (!isPng(bytes, size) && !isJpeg(bytes, size))) {
        *err += name + ": is neither PNG nor JPEG (the only image formats of core glTF 2.0)\n";
        return false;
    }
    int w = 0, h = 0, comp = 0;
    const bool known =
        isPng(bytes, size) ? pngSize(bytes, size, w, h) : stbi_info_from_memory(bytes, size, &w, &h, &comp);
    if (!known || w <= 0 || h <= 0) {
        *err += name + ": cannot be decoded (" +
                (stbi_failure_reason() ? stbi_failure_reason() : "bad header") + ")\n";
        return false;
    }
    const std::uint64_t texels = std::uint64_t(w) * std::uint64_t(h);
    if (std::uint32_t(w) > kMaxImageDimension || std::uint32_t(h) > kMaxImageDimension ||
        texels > kMaxImageTexels) {
        *err += name + ": is " + std::to_string(w) + "x" + std::to_string(h) +
                ", larger than glint's limit of " + std::to_string(kMaxImageDimension) +
                " texels per side and " + std::to_string(kMaxImageTexels) + " texels per image\n";
        return false;
    }
    if (ctx.decodedBytes + texels * 4 > kMaxTotalTextureBytes) {
        *err += name + ": the file's images together exceed glint's limit of " +
                std::to_string(kMaxTotalTextureBytes >> 20) + " MiB of decoded texels\n";
        return false;
    }
    int dw = 0, dh = 0, dc = 0;
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &dw, &dh, &dc, 4);
    if (!pixels || dw != w || dh != h) {
        stbi_image_free(pixels);
        *err +=
            name + ": cannot be decoded (" + (stbi_failure_reason() ? stbi_failure_reason() : "?") + ")\n";
        return false;
    }
    ctx.decodedBytes += texels * 4;
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + texels * 4);
    stbi_image_free(pixels);
    return true;
}

} // namespace glint::scene::gltf
