#pragma once
// Every limit a glTF file is held to. docs/SECURITY.md lists these values; keep them in step.
#include <cstddef>
#include <cstdint>

namespace glint::scene::gltf {

// The scene file itself and each external buffer or image file it names.
inline constexpr std::uint64_t kMaxFileBytes = 512ull << 20;
// Nesting of JSON arrays/objects. tinygltf parses `extras` recursively, so deep nesting would
// overflow its stack; no real asset comes near this.
inline constexpr int kMaxJsonDepth = 128;
// Levels of the node hierarchy (traversal is iterative; this bounds work and transform error).
inline constexpr int kMaxNodeDepth = 1024;
// Decoded images: per side, per image and for all images of a file together.
inline constexpr std::uint32_t kMaxImageDimension = 16384;
inline constexpr std::uint64_t kMaxImageTexels = 1ull << 26;       // 64 Mi texels = 256 MiB RGBA8
inline constexpr std::uint64_t kMaxTotalTextureBytes = 1ull << 30; // 1 GiB RGBA8 over all images
// Vertices and indices glint builds from the file (accessors can be reused by many primitives,
// so the output can be much larger than the file without this).
inline constexpr std::uint64_t kMaxGeometryBytes = 1ull << 30;

} // namespace glint::scene::gltf
