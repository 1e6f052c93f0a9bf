#include "common/scene_geometry.h"

#include "common/formats.h"
#include "gpu/context.h"
#include "scene/frame_uniforms.h"

#include <cstddef>

namespace glint::passes {

gpu::GraphicsPipelineDesc scenePipelineDesc(const std::string& fragmentShader,
                                            std::vector<VkFormat> colorFormats) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "scene.vert";
    d.fragmentShader = fragmentShader;
    d.bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}, {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}};
    d.pushConstantBytes = sizeof(scene::DrawConstants);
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
               VkBuffer frameUniforms, const ExtraBindings& extraBindings) {
    VkCommandBuffer cmd = ctx.cmd();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = scene.vertexBuffer();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, scene.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
    const VkSampler sampler = ctx.gpu().sampler(gpu::SamplerKind::LinearRepeat);
    uint32_t boundMaterial = UINT32_MAX;
    for (const scene::DrawItem& item : scene.draws()) {
        if (item.material != boundMaterial) {
            gpu::DescriptorWriter w;
            w.uniformBuffer(0, frameUniforms, 0, sizeof(scene::FrameUniforms))
                .sampledImage(1, scene.baseColorView(item.material), sampler,
                              VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);
            if (extraBindings)
                extraBindings(w);
            w.push(ctx.gpu(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout());
            boundMaterial = item.material;
        }
        const scene::DrawConstants constants = scene.constants(item);
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                           0, sizeof(constants), &constants);
        vkCmdDrawIndexed(cmd, item.indexCount, 1, item.firstIndex, item.vertexOffset, 0);
    }
}

} // namespace glint::passes
