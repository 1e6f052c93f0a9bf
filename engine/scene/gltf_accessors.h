#pragma once
// Reading glTF accessors with every bound checked (internal to the glTF loader).
#include <glm/glm.hpp>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace glint::scene::gltf {

// Each throws glint::Error whose message starts with `where`.
std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& where);
std::vector<glm::vec2> readVec2(const tinygltf::Model& model, int accessor, const std::string& where);
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& where);

} // namespace glint::scene::gltf
