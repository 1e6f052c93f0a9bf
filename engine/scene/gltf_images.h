#pragma once
// The image decoder glint gives tinygltf in place of its own: only PNG and JPEG, the source
// bytes checked against their buffer, and the declared dimensions capped before decoding.
#include <cstdint>
#include <string>
#include <tiny_gltf.h>

namespace glint::scene::gltf {

struct ImageLoadContext {
    const tinygltf::Model* model = nullptr; // being filled by tinygltf: its buffers are loaded first
    std::uint64_t decodedBytes = 0;         // over all images of the file, against kMaxTotalTextureBytes
};

// A tinygltf::LoadImageDataFunction; `user` is an ImageLoadContext.
bool decodeImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int, int,
                 const unsigned char* bytes, int size, void* user);

} // namespace glint::scene::gltf
