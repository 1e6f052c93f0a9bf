#include "common/scene_geometry.h"

#include "common/formats.h"
#include "core/error.h"
#include "gpu/context.h"
#include "scene/frame_uniforms.h"

#include <cstddef>

namespace glint::passes {

gpu::GraphicsPipelineDesc scenePipelineDesc(const std::string& fragmentShader,
                                            std::vector<VkFormat> colorFormats) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "scene.vert";
    d.fragmentShader = fragmentShader;
    d.vertexLayout.bindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.vertexLayout.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
                                 {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
                                 {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv)}};
    d.colorFormats = std::move(colorFormats);
    d.depthFormat = kDepthFormat;
    d.depthTest = true;
    d.depthWrite = true;
    d.depthCompare = VK_COMPARE_OP_LESS;
    d.cullMode = VK_CULL_MODE_NONE; // glTF files are not reliably closed or consistently wound
    return d;
}

void drawScene(graph::PassContext& ctx, const scene::SceneGpu& scene, const gpu::GraphicsPipeline& pipeline,
               graph::BufferHandle frameUniforms, const ExtraBindings& extraBindings) {
    VkCommandBuffer cmd = ctx.cmd();
    graph::PassBindings bindings = ctx.bindPipeline(pipeline);
    bindings.bind("FrameUniforms", frameUniforms);
    if (extraBindings)
        extraBindings(bindings);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = scene.vertexBuffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    uint32_t boundMaterial = UINT32_MAX;
    for (const scene::DrawItem& item : scene.draws()) {
        if (item.material != boundMaterial) {
            // Scene textures live outside the graph, read-only since their upload.
            bindings
                .bindExternal("baseColorTexture", scene.baseColorView(item.material),
                              VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL, gpu::SamplerKind::LinearRepeat)
                .commit();
            boundMaterial = item.material;
        }
        bindings.pushConstants(scene.constants(item));
        vkCmdDrawIndexed(cmd, item.indexCount, 1, item.firstIndex, item.vertexOffset, 0);
    }
}

const scene::SceneGpu& requireScene(const scene::SceneGpu* scene, const char* pass) {
    if (!scene)
        throw Error(std::string(pass) + " pass: Inputs::scene is not set (the uploaded scene to draw)");
    return *scene;
}

} // namespace glint::passes
