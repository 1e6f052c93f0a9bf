#pragma once
// File access for glTF scenes: the only code that opens files on a scene's behalf. Every URI is
// resolved inside the scene's folder (after percent-decoding and symlink resolution) and only
// regular files under kMaxFileBytes are read, without blocking on FIFOs or devices.
#include <cstdint>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace glint::scene::gltf {

// Reads a regular file of at most kMaxFileBytes. On failure returns false and sets `problem`
// to a short reason: "no such file", "is a directory", "not a regular file", "is larger than ...".
bool readRegularFile(const std::string& path, std::vector<uint8_t>& out, std::string& problem);

// The scene folder, canonical (symlinks resolved). Throws nothing; empty on failure.
std::string canonicalFolder(const std::string& folder);

// Percent-decodes as tinygltf does ('+' is a space). False on a malformed escape or a NUL byte.
bool percentDecode(const std::string& uri, std::string& decoded);

// Resolves a relative, already decoded URI against `folder` (canonical). Returns the canonical
// path, or empty with `problem` set. Problems never say anything about files outside the folder.
std::string resolveInFolder(const std::string& folder, const std::string& decoded, std::string& problem);

// tinygltf callbacks that open only files inside `folder`. `folder` must outlive the loader.
tinygltf::FsCallbacks confinedCallbacks(const std::string& folder);

} // namespace glint::scene::gltf
