#pragma once
// glTF files written by the tests themselves (through tinygltf), good and broken.
#include <string>
#include <tiny_gltf.h>

namespace glint::testing {

// A unit cube with UVs whose base color texture is a red/blue checkerboard (4x4 squares of 8x8 texels); one
// camera looking at it from +Z. Buffers and the image are embedded as data URIs.
tinygltf::Model texturedCubeModel();

// Writes `model` to `path` (.gltf: JSON with embedded data; .glb: binary).
void writeModel(const tinygltf::Model& model, const std::string& path);

// A fresh folder for this test's files.
std::string testFolder(const std::string& name);

} // namespace glint::testing
