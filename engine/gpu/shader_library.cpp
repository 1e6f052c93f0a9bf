#include "gpu/shader_library.h"

#include "core/error.h"

#include <string>

namespace glint::shaders {
struct EmbeddedShader {
    std::string_view name;
    std::span<const uint32_t> code;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const std::size_t kEmbeddedShaderCount;
} // namespace glint::shaders

namespace glint::gpu {

std::span<const uint32_t> embeddedShader(std::string_view name) {
    for (std::size_t i = 0; i < shaders::kEmbeddedShaderCount; ++i)
        if (shaders::kEmbeddedShaders[i].name == name)
            return shaders::kEmbeddedShaders[i].code;
    std::string known;
    for (std::string_view n : embeddedShaderNames())
        known += (known.empty() ? "" : ", ") + std::string(n);
    throw Error("unknown shader '" + std::string(name) + "' (embedded: " + known + ")");
}

std::vector<std::string_view> embeddedShaderNames() {
    std::vector<std::string_view> names;
    for (std::size_t i = 0; i < shaders::kEmbeddedShaderCount; ++i)
        names.push_back(shaders::kEmbeddedShaders[i].name);
    return names;
}

} // namespace glint::gpu
