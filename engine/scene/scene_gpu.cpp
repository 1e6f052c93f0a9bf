#include "scene/scene_gpu.h"

#include "core/error.h"
#include "gpu/barrier.h"
#include "gpu/context.h"

#include <cstring>

namespace glint::scene {
namespace {

std::unique_ptr<gpu::Buffer> deviceBuffer(gpu::Context& ctx, const void* data, VkDeviceSize bytes,
                                          VkBufferUsageFlags usage) {
    gpu::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload);
    staging.upload(data, bytes);
    auto buffer = std::make_unique<gpu::Buffer>(ctx, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                gpu::MemoryUsage::GpuOnly);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), buffer->handle(), 1, &region);
        gpu::cmdBarrier(cmd,
                        gpu::BufferBarrierDesc{.buffer = buffer->handle(),
                                               .srcStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                               .srcAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                               .dstStage = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                                                           VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                                               .dstAccess = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
                                                            VK_ACCESS_2_INDEX_READ_BIT});
    });
    return buffer;
}

// Checked before any Vulkan call: an oversized image would otherwise reach vkCreateImage.
void checkTexture(const gpu::Context& ctx, const std::string& scene, const TextureData& t,
                  std::size_t index) {
    const uint32_t limit = ctx.properties().limits.maxImageDimension2D;
    const std::string name = "scene '" + scene + "': texture " + std::to_string(index) + " '" + t.name + "'";
    if (t.width == 0 || t.height == 0 || t.width > limit || t.height > limit)
        throw Error(name + " is " + std::to_string(t.width) + "x" + std::to_string(t.height) +
                    ", outside this device's maxImageDimension2D (" + std::to_string(limit) + ")");
    if (t.rgba8.size() != std::size_t(t.width) * t.height * 4)
        throw Error(name + " has " + std::to_string(t.rgba8.size()) + " bytes of texels, expected " +
                    std::to_string(std::size_t(t.width) * t.height * 4));
}

std::unique_ptr<gpu::Image> uploadTexture(gpu::Context& ctx, const TextureData& t) {
    auto image = std::make_unique<gpu::Image>(
        ctx, gpu::ImageDesc{t.name.empty() ? "texture" : t.name, VK_FORMAT_R8G8B8A8_SRGB, t.width, t.height,
                            1, 1, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    gpu::Buffer staging(ctx, t.rgba8.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload);
    staging.upload(t.rgba8.data(), t.rgba8.size());
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        gpu::cmdBarrier(cmd, gpu::ImageBarrierDesc{.image = image->handle(),
                                                   .range = image->fullRange(),
                                                   .dstStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                                   .dstAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                   .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL});
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {t.width, t.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.handle(), image->handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               1, &region);
        // From here on the texture is read-only, in the layout every scene shader samples it in.
        gpu::cmdBarrier(cmd, gpu::ImageBarrierDesc{.image = image->handle(),
                                                   .range = image->fullRange(),
                                                   .srcStage = VK_PIPELINE_STAGE_2_COPY_BIT,
                                                   .srcAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                   .dstStage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                                   .dstAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                   .oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                   .newLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL});
    });
    return image;
}

} // namespace

SceneGpu::SceneGpu(gpu::Context& context, const Scene& scene) : scene_(scene) {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<std::pair<uint32_t, int32_t>> meshRanges; // first index, vertex offset
    for (const Mesh& m : scene.meshes) {
        meshRanges.push_back({static_cast<uint32_t>(indices.size()), static_cast<int32_t>(vertices.size())});
        vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
        indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    }
    if (vertices.empty() || indices.empty())
        throw Error("scene '" + scene.name + "' has nothing to draw");
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        checkTexture(context, scene.name, scene.textures[i], i);
    vertices_ = deviceBuffer(context, vertices.data(), vertices.size() * sizeof(Vertex),
                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    indices_ = deviceBuffer(context, indices.data(), indices.size() * sizeof(uint32_t),
                            VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    for (const TextureData& t : scene.textures)
        textures_.push_back(uploadTexture(context, t));
    textures_.push_back(uploadTexture(context, TextureData{"white", 1, 1, {255, 255, 255, 255}}));
    for (const Instance& inst : scene.instances) {
        const Mesh& m = scene.meshes[inst.mesh];
        draws_.push_back({meshRanges[inst.mesh].first, static_cast<uint32_t>(m.indices.size()),
                          meshRanges[inst.mesh].second, m.material, inst.transform});
    }
}

VkImageView SceneGpu::baseColorView(uint32_t material) const {
    const int32_t t = scene_.materials.at(material).baseColorTexture;
    return t >= 0 ? textures_.at(static_cast<std::size_t>(t))->view() : textures_.back()->view();
}

VkImageView SceneGpu::whiteView() const {
    return textures_.back()->view();
}

DrawConstants SceneGpu::constants(const DrawItem& draw) const {
    const Material& m = scene_.materials.at(draw.material);
    return {draw.transform, m.baseColor,
            glm::vec4(m.metallic, m.roughness, m.reflectionMask, m.baseColorTexture >= 0 ? 1.0f : 0.0f),
            glm::vec4(m.roughnessVariation, m.roughnessTileSize, 0.0f, 0.0f)};
}

} // namespace glint::scene
