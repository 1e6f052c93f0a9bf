#pragma once
// JSON-level validation of a glTF 2.0 document before tinygltf sees it: the asset version,
// the JSON type of every property glint reads (tinygltf silently ignores wrong types),
// required properties, and every buffer/image URI (confined to the scene's folder).
#include <string>
#include <string_view>

namespace glint::scene::gltf {

// Throws glint::Error naming `path` and the property, e.g. "materials[0].normalTexture: 'index' is
// required". `folder` is the canonical folder URIs resolve in. `json` must be depth-checked.
void validateDocument(std::string_view json, const std::string& path, const std::string& folder);

} // namespace glint::scene::gltf
