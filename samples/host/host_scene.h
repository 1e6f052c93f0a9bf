#pragma once
// The scene as glint-host draws it: glint's CPU scene data (scene::Scene) in the host's
// own vertex/index buffers, and one draw per instance with its push constants.
#include "host_resources.h"
#include "scene/scene.h"

#include <glm/glm.hpp>
#include <vector>

namespace glint::host {

// The host's per-draw push constants: the layout of glint's scene_draw.glsl, which the
// host's shaders include to shade with glint's material functions.
struct DrawPush {
    glm::mat4 model;
    glm::vec4 baseColor;
    glm::vec4 params;    // metallic, roughness, reflection mask, has base color texture (0 here)
    glm::vec4 variation; // roughness variation, its tile size, -, -
};
static_assert(sizeof(DrawPush) == 112);

struct HostDraw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;
    DrawPush push;
};

class HostScene {
public:
    // Throws glint::Error when the scene has base colour textures (the host draws
    // untextured materials only, which is all the built-in temple has).
    HostScene(VkPhysicalDevice physicalDevice, VkDevice device, const scene::Scene& scene);
    ~HostScene();
    HostScene(const HostScene&) = delete;
    HostScene& operator=(const HostScene&) = delete;

    void draw(VkCommandBuffer cmd, VkPipelineLayout layout) const;

private:
    VkDevice device_;
    HostBuffer vertices_;
    HostBuffer indices_;
    std::vector<HostDraw> draws_;
};

} // namespace glint::host
