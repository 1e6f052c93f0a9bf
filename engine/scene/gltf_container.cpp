#include "scene/gltf_container.h"

#include "scene/gltf_error.h"
#include "scene/gltf_limits.h"

#include <cstring>

namespace glint::scene::gltf {
namespace {

constexpr uint32_t kMagic = 0x46546C67;     // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

uint32_t u32(const std::vector<uint8_t>& b, std::size_t at) {
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4); // glTF binaries are little-endian, like every host glint runs on
    return v;
}

std::string_view binaryJson(const std::vector<uint8_t>& bytes, const std::string& path) {
    if (bytes.size() < 20)
        fail(path, "is too short for a glTF binary (" + std::to_string(bytes.size()) + " bytes)");
    const uint32_t version = u32(bytes, 4);
    if (version == 1)
        fail(path, "glTF 1.0 is not supported (binary container version 1); convert it to glTF 2.0");
    if (version != 2)
        fail(path, "unsupported glTF binary container version " + std::to_string(version));
    const uint64_t length = u32(bytes, 8);
    if (length > bytes.size())
        fail(path, "is truncated: its header declares " + std::to_string(length) + " bytes, the file has " +
                       std::to_string(bytes.size()));
    const uint64_t jsonLength = u32(bytes, 12);
    if (u32(bytes, 16) != kJsonChunk)
        fail(path, "the first chunk of the glTF binary is not JSON");
    if (20 + jsonLength > length)
        fail(path, "the JSON chunk (" + std::to_string(jsonLength) + " bytes) runs past the end of the file");
    const uint64_t binAt = 20 + jsonLength;
    if (binAt + 8 <= length) {
        const uint64_t binLength = u32(bytes, binAt);
        if (u32(bytes, binAt + 4) == kBinChunk && binAt + 8 + binLength > length)
            fail(path,
                 "the BIN chunk (" + std::to_string(binLength) + " bytes) runs past the end of the file");
    }
    std::string_view json(reinterpret_cast<const char*>(bytes.data()) + 20,
                          static_cast<std::size_t>(jsonLength));
    while (!json.empty() && json.back() == '\0') // some writers pad the chunk with NULs instead of spaces
        json.remove_suffix(1);
    return json;
}

} // namespace

int jsonDepth(std::string_view json, int limit) {
    int depth = 0, deepest = 0;
    bool inString = false, escaped = false;
    for (char c : json) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > deepest && (deepest = depth) > limit)
                return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

Container inspectContainer(const std::vector<uint8_t>& bytes, const std::string& path) {
    Container c;
    c.binary = bytes.size() >= 4 && u32(bytes, 0) == kMagic;
    if (c.binary) {
        c.json = binaryJson(bytes, path);
    } else {
        c.json = {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
        if (c.json.substr(0, 3) == "\xEF\xBB\xBF") // a UTF-8 byte order mark, which JSON parsers skip
            c.json.remove_prefix(3);
        const std::size_t first = c.json.find_first_not_of(" \t\r\n");
        if (first == std::string_view::npos || c.json[first] != '{')
            fail(path, bytes.empty() ? "is empty"
                                     : "is neither a glTF binary (no 'glTF' magic) nor glTF JSON (no '{')");
    }
    if (jsonDepth(c.json, kMaxJsonDepth) > kMaxJsonDepth)
        fail(path, "JSON is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return c;
}

} // namespace glint::scene::gltf
