#pragma once
// Shared by the glTF fuzz targets: the CPU-side loader only, on bytes in memory, with URIs
// resolving in a scratch folder that holds a few real files and a few traps.
#include <cstddef>
#include <cstdint>

namespace glint::fuzz {

// Loads `data` as a scene named `name`; glint::Error is the expected outcome for most inputs,
// anything else escaping (another exception, a crash, a sanitizer report) is a finding.
void loadScene(const uint8_t* data, std::size_t size, const char* name);

} // namespace glint::fuzz
