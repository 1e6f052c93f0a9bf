#include "gpu/shader_reflection.h"

#include "core/error.h"

#include <algorithm>
#include <memory>
#include <spirv_cross_c.h>

namespace glint::gpu {
namespace {

struct ContextDeleter {
    void operator()(spvc_context_s* c) const { spvc_context_destroy(c); }
};

// The resource lists glint's pipelines can hold, and the descriptor each becomes.
struct ResourceKind {
    spvc_resource_type type;
    VkDescriptorType descriptor;
    bool block; // named by the block type
};
constexpr ResourceKind kKinds[] = {
    {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, true},
    {SPVC_RESOURCE_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, true},
    {SPVC_RESOURCE_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, false},
    {SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, false},
};
// Declared by SPIR-V but never by glint's shaders: refused with a clear message.
constexpr spvc_resource_type kUnsupported[] = {
    SPVC_RESOURCE_TYPE_SEPARATE_IMAGE, SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, SPVC_RESOURCE_TYPE_SUBPASS_INPUT,
    SPVC_RESOURCE_TYPE_ACCELERATION_STRUCTURE};

// SPIRV-Cross makes up "_<id>" or "_<id>_<id>" for what has no OpName.
bool unnamed(const std::string& name) {
    if (name.size() < 2 || name[0] != '_')
        return name.empty();
    return name.find_first_not_of("0123456789_") == std::string::npos;
}

std::span<const spvc_reflected_resource> list(spvc_resources resources, spvc_resource_type type) {
    const spvc_reflected_resource* items = nullptr;
    size_t count = 0;
    spvc_resources_get_resource_list_for_type(resources, type, &items, &count);
    return {items, count};
}

} // namespace

const char* descriptorTypeName(VkDescriptorType type) {
    switch (type) {
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
        return "uniform buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
        return "storage buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
        return "storage image";
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
        return "sampled image";
    default:
        return "unsupported descriptor";
    }
}

const ShaderBinding* ShaderInterface::find(std::string_view name) const {
    for (const ShaderBinding& b : bindings)
        if (b.name == name)
            return &b;
    return nullptr;
}

std::string ShaderInterface::describe() const {
    std::string out;
    for (const ShaderBinding& b : bindings) {
        out += (out.empty() ? "" : ", ") + b.name + " (binding " + std::to_string(b.binding) + ", " +
               descriptorTypeName(b.type);
        out += b.count > 1 ? "[" + std::to_string(b.count) + "])" : ")";
    }
    return out.empty() ? "no bindings" : out;
}

ShaderInterface reflectShader(std::span<const uint32_t> spirv, const std::string& shader) {
    spvc_context raw = nullptr;
    if (spvc_context_create(&raw) != SPVC_SUCCESS)
        throw Error("shader '" + shader + "': SPIRV-Cross could not create a context");
    const std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
    auto fail = [&](const std::string& what) {
        throw Error("shader '" + shader + "': " + what + " (" + spvc_context_get_last_error_string(raw) +
                    ")");
    };
    spvc_parsed_ir ir = nullptr;
    if (spvc_context_parse_spirv(raw, spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS)
        fail("SPIR-V could not be parsed");
    spvc_compiler compiler = nullptr;
    if (spvc_context_create_compiler(raw, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                     &compiler) != SPVC_SUCCESS)
        fail("SPIR-V could not be reflected");
    spvc_resources resources = nullptr;
    if (spvc_compiler_create_shader_resources(compiler, &resources) != SPVC_SUCCESS)
        fail("resources could not be listed");

    ShaderInterface out;
    out.shader = shader;
    for (const ResourceKind& kind : kKinds) {
        for (const spvc_reflected_resource& r : list(resources, kind.type)) {
            ShaderBinding b;
            b.name = kind.block ? spvc_compiler_get_name(compiler, r.base_type_id) : r.name;
            if (b.name.empty())
                b.name = r.name;
            // glslang writes every name unless told not to (-g0, or a stripping optimizer).
            if (unnamed(b.name))
                throw Error(
                    "shader '" + shader + "': binding " +
                    std::to_string(spvc_compiler_get_decoration(compiler, r.id, SpvDecorationBinding)) +
                    " has no name in its SPIR-V (compiled with -g0 or stripped?); glint binds "
                    "resources by the shader's names, so keep them");
            b.set = spvc_compiler_get_decoration(compiler, r.id, SpvDecorationDescriptorSet);
            b.binding = spvc_compiler_get_decoration(compiler, r.id, SpvDecorationBinding);
            b.type = kind.descriptor;
            if (b.set != 0)
                throw Error("shader '" + shader + "': '" + b.name + "' is in descriptor set " +
                            std::to_string(b.set) + "; glint's pipelines have one push-descriptor set (0)");
            const spvc_type type = spvc_compiler_get_type_handle(compiler, r.type_id);
            for (unsigned d = 0; d < spvc_type_get_num_array_dimensions(type); ++d) {
                if (!spvc_type_array_dimension_is_literal(type, d))
                    throw Error("shader '" + shader + "': the array size of '" + b.name +
                                "' is a specialization constant; glint needs a literal size");
                b.count *= spvc_type_get_array_dimension(type, d);
            }
            out.bindings.push_back(std::move(b));
        }
    }
    for (spvc_resource_type type : kUnsupported)
        if (!list(resources, type).empty())
            throw Error("shader '" + shader + "': '" + list(resources, type).front().name +
                        "' is a separate image, sampler, subpass input or acceleration structure; glint "
                        "binds combined image samplers, storage images and buffers only");
    for (const spvc_reflected_resource& r : list(resources, SPVC_RESOURCE_TYPE_PUSH_CONSTANT)) {
        size_t bytes = 0;
        if (spvc_compiler_get_declared_struct_size(
                compiler, spvc_compiler_get_type_handle(compiler, r.base_type_id), &bytes) != SPVC_SUCCESS)
            fail("the size of push-constant block '" + std::string(r.name) + "' is unknown");
        out.pushConstantBytes = std::max(out.pushConstantBytes, static_cast<uint32_t>(bytes));
    }
    std::sort(out.bindings.begin(), out.bindings.end(),
              [](const ShaderBinding& x, const ShaderBinding& y) { return x.binding < y.binding; });
    for (std::size_t i = 1; i < out.bindings.size(); ++i)
        if (out.bindings[i].binding == out.bindings[i - 1].binding)
            throw Error("shader '" + shader + "': '" + out.bindings[i - 1].name + "' and '" +
                        out.bindings[i].name + "' share binding " + std::to_string(out.bindings[i].binding));
    return out;
}

ShaderInterface mergeInterfaces(const ShaderInterface& a, const ShaderInterface& b) {
    ShaderInterface out = a;
    out.shader = a.shader + " + " + b.shader;
    out.pushConstantBytes = std::max(a.pushConstantBytes, b.pushConstantBytes);
    for (const ShaderBinding& nb : b.bindings) {
        auto same = std::find_if(out.bindings.begin(), out.bindings.end(),
                                 [&](const ShaderBinding& x) { return x.binding == nb.binding; });
        if (same == out.bindings.end()) {
            out.bindings.push_back(nb);
            continue;
        }
        if (same->type != nb.type || same->count != nb.count || same->name != nb.name)
            throw Error("shaders '" + a.shader + "' and '" + b.shader + "' disagree on binding " +
                        std::to_string(nb.binding) + ": '" + same->name + "' (" +
                        descriptorTypeName(same->type) + ") vs '" + nb.name + "' (" +
                        descriptorTypeName(nb.type) + ")");
    }
    std::sort(out.bindings.begin(), out.bindings.end(),
              [](const ShaderBinding& x, const ShaderBinding& y) { return x.binding < y.binding; });
    return out;
}

} // namespace glint::gpu
