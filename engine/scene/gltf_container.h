#pragma once
// Telling .gltf from .glb by content (the binary magic), checking the binary container's
// header and chunks, and bounding JSON nesting before any JSON parser sees the text.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glint::scene::gltf {

struct Container {
    bool binary = false;
    std::string_view json; // the JSON text (the JSON chunk of a binary file)
};

// Throws glint::Error naming `path` for a malformed container, glTF 1.0 binaries, or JSON
// nested deeper than kMaxJsonDepth.
Container inspectContainer(const std::vector<uint8_t>& bytes, const std::string& path);

// Depth of the deepest array/object in `json` (strings skipped), stopping early past `limit`.
int jsonDepth(std::string_view json, int limit);

} // namespace glint::scene::gltf
