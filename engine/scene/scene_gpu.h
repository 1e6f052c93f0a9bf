#pragma once
// A scene uploaded once to the device: one vertex and one index buffer for all meshes,
// a sampled sRGB image per texture, and a draw list. It is immutable after upload (the
// upload's own barrier makes it visible to every later use), so passes draw from it
// without declaring it to the render graph.
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "scene/scene.h"

#include <memory>
#include <vector>

namespace glint::gpu {
class Context;
}

namespace glint::scene {

// Per-draw push constants shared by every scene shader (shaders/include/scene_draw.glsl).
struct DrawConstants {
    glm::mat4 model;
    glm::vec4 baseColor;
    glm::vec4 params;    // metallic, roughness, reflection mask, has base color texture
    glm::vec4 variation; // roughness variation, its tile size, -, -
};
static_assert(sizeof(DrawConstants) == 112);

struct DrawItem {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;
    uint32_t material = 0;
    glm::mat4 transform{1.0f};
};

class SceneGpu {
public:
    SceneGpu(gpu::Context& context, const Scene& scene);

    const Scene& scene() const { return scene_; }
    VkBuffer vertexBuffer() const { return vertices_->handle(); }
    VkBuffer indexBuffer() const { return indices_->handle(); }
    const std::vector<DrawItem>& draws() const { return draws_; }
    // The material's base color texture, or a 1x1 white one.
    VkImageView baseColorView(uint32_t material) const;
    // The 1x1 white texture (READ_ONLY_OPTIMAL): a valid view for bindings a shader never reads.
    VkImageView whiteView() const;
    DrawConstants constants(const DrawItem& draw) const;

private:
    Scene scene_;
    std::unique_ptr<gpu::Buffer> vertices_;
    std::unique_ptr<gpu::Buffer> indices_;
    std::vector<std::unique_ptr<gpu::Image>> textures_; // last one: white
    std::vector<DrawItem> draws_;
};

} // namespace glint::scene
