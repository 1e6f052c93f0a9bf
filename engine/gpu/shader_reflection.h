#pragma once
// What a shader declares, read from its SPIR-V with SPIRV-Cross (its C API): every
// descriptor binding by name, and the size of its push-constant block. Pipelines build
// their descriptor set and pipeline layouts from this, so a binding is stated once, in
// the shader; passes bind by the shader's names (graph/pass_bindings.h).
#include <cstdint>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

struct ShaderBinding {
    // Images and samplers: the variable's name ("sceneColorTexture"). Uniform and storage
    // buffers: the block's name ("FrameUniforms"), which GLSL authors see whether or not
    // the block has an instance name.
    std::string name;
    uint32_t set = 0;
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_MAX_ENUM;
    uint32_t count = 1; // array size (e.g. one storage image per mip level)
};

struct ShaderInterface {
    std::string shader;                  // labels errors: "ssr.comp", "scene.vert + gbuffer.frag"
    std::vector<ShaderBinding> bindings; // sorted by binding number
    uint32_t pushConstantBytes = 0;      // 0: the shader has no push-constant block

    // nullptr when the shader declares no binding of that name.
    const ShaderBinding* find(std::string_view name) const;
    // "FrameUniforms (binding 0, uniform buffer), ..." for error messages.
    std::string describe() const;
};

// Throws glint::Error naming `shader` when the SPIR-V cannot be parsed or declares
// something glint's push-descriptor pipelines cannot hold (a set other than 0, an array
// sized by a specialization constant, an unsupported descriptor kind).
ShaderInterface reflectShader(std::span<const uint32_t> spirv, const std::string& shader);

// The stages of one pipeline together (vertex + fragment): a binding both declare must
// agree in number, type and size; push-constant blocks take the larger size.
ShaderInterface mergeInterfaces(const ShaderInterface& a, const ShaderInterface& b);

const char* descriptorTypeName(VkDescriptorType type);

} // namespace glint::gpu
