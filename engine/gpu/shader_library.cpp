#include "gpu/shader_library.h"

#include "core/error.h"
#include "glint_shaders_shaders.h"

namespace glint::gpu {

std::span<const uint32_t> ShaderLibrary::find(std::string_view shader) const {
    for (const EmbeddedShader& s : shaders_)
        if (s.name == shader)
            return s.code;
    std::string known;
    for (std::string_view n : names())
        known += (known.empty() ? "" : ", ") + std::string(n);
    throw Error("unknown shader '" + std::string(shader) + "' in shader library '" + name_ +
                "' (embedded: " + known + ")");
}

std::vector<std::string_view> ShaderLibrary::names() const {
    std::vector<std::string_view> out;
    for (const EmbeddedShader& s : shaders_)
        out.push_back(s.name);
    return out;
}

const ShaderLibrary& glintShaderLibrary() {
    static const ShaderLibrary library("glint", embedded::glint_shaders());
    return library;
}

std::span<const uint32_t> embeddedShader(std::string_view name) {
    return glintShaderLibrary().find(name);
}

std::vector<std::string_view> embeddedShaderNames() {
    return glintShaderLibrary().names();
}

} // namespace glint::gpu
