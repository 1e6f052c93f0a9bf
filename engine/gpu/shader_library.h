#pragma once
// SPIR-V compiled from shaders/ at build time and embedded in the binary.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace glint::gpu {

// The SPIR-V of a shader by file name, e.g. "ssr.comp". Throws glint::Error naming the
// shader and listing the ones that exist when it is unknown.
std::span<const uint32_t> embeddedShader(std::string_view name);
std::vector<std::string_view> embeddedShaderNames();

} // namespace glint::gpu
