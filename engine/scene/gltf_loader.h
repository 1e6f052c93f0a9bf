#pragma once
// glTF 2.0 (.gltf with embedded or external buffers and images, .glb) through tinygltf.
#include "scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glint::scene {

struct GltfOptions {
    // The documented reflection-mask rule: a material is reflective (mask 1) when its
    // metallic factor is at least `reflectiveMetallic` or its roughness factor at most
    // `reflectiveRoughness`. Set both out of range to turn SSR off for a file.
    float reflectiveMetallic = 0.5f;
    float reflectiveRoughness = 0.35f;
};

// Throws glint::Error naming the file and the problem: missing or truncated files,
// wrong accessor types, indices out of range, missing buffers, non-finite positions,
// cyclic node graphs, required extensions glint does not support, no triangles at all.
// Only regular files are read; every buffer/image URI must resolve inside the file's folder.
// docs/SECURITY.md lists what is validated and every size limit.
Scene loadGltf(const std::string& path, const GltfOptions& options = {});

// The same from bytes already in memory (.gltf or .glb, told apart by the binary magic);
// `path` names the file in errors and URIs resolve inside `folder`. No GPU involved.
Scene loadGltfFromMemory(const std::vector<uint8_t>& bytes, const std::string& path,
                         const std::string& folder, const GltfOptions& options = {});

float reflectionMaskFor(float metallic, float roughness, const GltfOptions& options);

} // namespace glint::scene
