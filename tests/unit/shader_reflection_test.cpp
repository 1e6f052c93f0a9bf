// SPIR-V reflection (gpu/shader_reflection.h) of glint's own shaders, without a device:
// names, binding numbers, descriptor types, array sizes and push-constant sizes come from
// the SPIR-V, and what glint cannot hold is refused naming the shader.
#include "core/error.h"
#include "gpu/shader_library.h"
#include "gpu/shader_reflection.h"

#include <gtest/gtest.h>
#include <vector>

using namespace glint;
using namespace glint::gpu;

namespace {
ShaderInterface reflect(const char* shader) {
    return reflectShader(embeddedShader(shader), shader);
}
void expectBinding(const ShaderInterface& s, const char* name, uint32_t binding, VkDescriptorType type,
                   uint32_t count = 1) {
    const ShaderBinding* b = s.find(name);
    ASSERT_NE(b, nullptr) << name << " not in " << s.describe();
    EXPECT_EQ(b->binding, binding) << name;
    EXPECT_EQ(b->type, type) << name;
    EXPECT_EQ(b->count, count) << name;
}
} // namespace

TEST(ShaderReflection, ReadsNamesTypesAndArraySizes) {
    const ShaderInterface hiz = reflect("hiz_single_pass.comp");
    ASSERT_EQ(hiz.bindings.size(), 3u) << hiz.describe();
    expectBinding(hiz, "depthTexture", 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    expectBinding(hiz, "levels", 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 16);
    expectBinding(hiz, "Counter", 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER); // a block: its type's name
    EXPECT_EQ(hiz.pushConstantBytes, 16u);                               // ivec2, int, uint
    EXPECT_EQ(hiz.find("nothing"), nullptr);
}

TEST(ShaderReflection, MergesTheStagesOfAGraphicsPipeline) {
    const ShaderInterface scene = mergeInterfaces(reflect("scene.vert"), reflect("gbuffer.frag"));
    EXPECT_EQ(scene.shader, "scene.vert + gbuffer.frag");
    expectBinding(scene, "FrameUniforms", 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
    expectBinding(scene, "baseColorTexture", 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    EXPECT_EQ(scene.pushConstantBytes, 112u); // DrawConstants: mat4 + 3 vec4
    const ShaderInterface lighting = mergeInterfaces(reflect("fullscreen.vert"), reflect("lighting.frag"));
    EXPECT_EQ(lighting.bindings.size(), 8u) << lighting.describe(); // G-buffer, depth, 3 environment maps
    EXPECT_EQ(lighting.pushConstantBytes, 0u);
}

TEST(ShaderReflection, StagesThatDisagreeOnABindingAreRefusedNamingBoth) {
    // Binding 0 is FrameUniforms in scene.vert and hdrTexture in composite.frag.
    try {
        mergeInterfaces(reflect("scene.vert"), reflect("composite.frag"));
        FAIL() << "conflicting stages must throw";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("'scene.vert'"), std::string::npos) << m;
        EXPECT_NE(m.find("'composite.frag'"), std::string::npos) << m;
        EXPECT_NE(m.find("binding 0"), std::string::npos) << m;
    }
}

TEST(ShaderReflection, NotSpirvIsAnErrorNamingTheShader) {
    const std::vector<uint32_t> junk{0x07230203u, 0x00010000u, 0u, 5u, 0u, 0xdeadbeefu};
    try {
        reflectShader(junk, "broken.comp");
        FAIL() << "junk SPIR-V must throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("shader 'broken.comp'"), std::string::npos) << e.what();
    }
}
