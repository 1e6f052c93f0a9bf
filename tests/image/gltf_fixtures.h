#pragma once
// glTF files written by the tests themselves (through tinygltf), good and broken.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace glint::testing {

// A unit cube with UVs whose base color texture is a red/blue checkerboard (4x4 squares of 8x8 texels); one
// camera looking at it from +Z. Buffers and the image are embedded as data URIs.
tinygltf::Model texturedCubeModel();

// Writes `model` to `path` (.gltf: JSON with embedded data; .glb: binary).
void writeModel(const tinygltf::Model& model, const std::string& path);

// What scene::loadGltf(path) throws (a glint::Error's text), or "(loaded without error)".
std::string loadError(const std::string& path);

// A fresh folder for this test's files.
std::string testFolder(const std::string& name);

// Crafted files for the hostile-input tests, built in memory (nothing large is committed).
// texturedCubeModel() as a JSON document (buffers and the image as data URIs), ready to break.
nlohmann::json cubeDocument();
// Writes `doc` as JSON text to `path`.
void writeDocument(const nlohmann::json& doc, const std::string& path);
// A glTF binary container holding `json` and, when not empty, a BIN chunk.
std::vector<uint8_t> glbContainer(const std::string& json, const std::vector<uint8_t>& bin);
// A PNG whose header claims width x height (its pixel data is only a stub: decoders that check
// the header first reject it without allocating anything).
std::vector<uint8_t> pngHeader(uint32_t width, uint32_t height);
// `base64` of `bytes`, for data URIs.
std::string base64(const std::vector<uint8_t>& bytes);
// JSON text with `depth` nested arrays, e.g. as a value of `extras`.
std::string nestedArrays(int depth);
void writeBytes(const std::vector<uint8_t>& bytes, const std::string& path);

} // namespace glint::testing
