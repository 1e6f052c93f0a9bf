#pragma once
// SPIR-V compiled at build time and embedded in a binary, one registry per library
// (cmake/GlintShaders.cmake). glint's passes use glint's own library; a program embedding
// its own shaders wraps its registry in a ShaderLibrary (or hands spans to the pipelines)
// and never displaces glint's.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint::gpu {

#ifndef GLINT_EMBEDDED_SHADER_DEFINED
#define GLINT_EMBEDDED_SHADER_DEFINED
struct EmbeddedShader {
    std::string_view name;
    std::span<const uint32_t> code;
};
#endif

class ShaderLibrary {
public:
    ShaderLibrary(std::string name, std::span<const EmbeddedShader> shaders)
        : name_(std::move(name)), shaders_(shaders) {}
    // The SPIR-V of a shader by file name, e.g. "ssr.comp". Throws glint::Error naming the
    // library and the shader and listing the ones that exist when it is unknown.
    std::span<const uint32_t> find(std::string_view shader) const;
    std::vector<std::string_view> names() const;
    const std::string& name() const { return name_; }

private:
    std::string name_;
    std::span<const EmbeddedShader> shaders_;
};

// glint's own shaders (shaders/).
const ShaderLibrary& glintShaderLibrary();
std::span<const uint32_t> embeddedShader(std::string_view name);
std::vector<std::string_view> embeddedShaderNames();

} // namespace glint::gpu
