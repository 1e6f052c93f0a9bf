#include "host_scene.h"

#include "core/error.h"

#include <cstring>

namespace glint::host {

HostScene::HostScene(VkPhysicalDevice physicalDevice, VkDevice device, const scene::Scene& scene)
    : device_(device) {
    if (!scene.textures.empty())
        throw Error("glint-host: scene '" + scene.name +
                    "' has textures; the host draws untextured materials only");
    std::vector<scene::Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<std::pair<uint32_t, int32_t>> ranges; // per mesh: first index, vertex offset
    for (const scene::Mesh& m : scene.meshes) {
        ranges.push_back({static_cast<uint32_t>(indices.size()), static_cast<int32_t>(vertices.size())});
        vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
        indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    }
    if (vertices.empty() || indices.empty())
        throw Error("glint-host: scene '" + scene.name + "' has nothing to draw");
    // Host-visible buffers the GPU reads directly: a sample needs no staging copy.
    vertices_ = createHostBuffer(physicalDevice, device, vertices.size() * sizeof(scene::Vertex),
                                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    std::memcpy(vertices_.mapped, vertices.data(), vertices.size() * sizeof(scene::Vertex));
    indices_ = createHostBuffer(physicalDevice, device, indices.size() * sizeof(uint32_t),
                                VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    std::memcpy(indices_.mapped, indices.data(), indices.size() * sizeof(uint32_t));
    for (const scene::Instance& inst : scene.instances) {
        const scene::Mesh& mesh = scene.meshes.at(inst.mesh);
        const scene::Material& m = scene.materials.at(mesh.material);
        HostDraw d;
        d.firstIndex = ranges[inst.mesh].first;
        d.indexCount = static_cast<uint32_t>(mesh.indices.size());
        d.vertexOffset = ranges[inst.mesh].second;
        d.push = {inst.transform, m.baseColor, glm::vec4(m.metallic, m.roughness, m.reflectionMask, 0.0f),
                  glm::vec4(m.roughnessVariation, m.roughnessTileSize, 0.0f, 0.0f)};
        draws_.push_back(d);
    }
}

HostScene::~HostScene() {
    destroyBuffer(device_, indices_);
    destroyBuffer(device_, vertices_);
}

void HostScene::draw(VkCommandBuffer cmd, VkPipelineLayout layout) const {
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices_.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (const HostDraw& d : draws_) {
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(DrawPush), &d.push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, d.vertexOffset, 0);
    }
}

} // namespace glint::host
