#pragma once
// A scene as plain CPU data: meshes, materials, textures, instances, one camera and one
// directional light. Built-in scenes and the glTF loader both produce this; SceneGpu
// uploads it.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace glint::scene {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list
    uint32_t material = 0;
};

struct TextureData {
    std::string name;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8; // sRGB-encoded base color
};

struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};
    int32_t baseColorTexture = -1; // index into Scene::textures, -1: none
    float metallic = 0.0f;
    float roughness = 0.8f;
    // 1: SSR may trace reflections for this surface (up to SsrSettings::maxRoughness);
    // 0: it never does.
    float reflectionMask = 0.0f;
    // Roughness varies per square tile of the world's xz plane by up to +-this (worn
    // stone slabs), tiles of roughnessTileSize world units; 0: uniform.
    float roughnessVariation = 0.0f;
    float roughnessTileSize = 1.0f;
};

struct Instance {
    uint32_t mesh = 0;
    glm::mat4 transform{1.0f};
};

struct Camera {
    glm::vec3 position{0.0f, 2.0f, 8.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float verticalFov = glm::radians(50.0f);
    float nearPlane = 0.1f;
    float farPlane = 200.0f;

    glm::mat4 view() const;
    // Vulkan conventions: depth in [0,1], y pointing down in NDC (so the image is upright).
    glm::mat4 projection(float aspect) const;
};

struct DirectionalLight {
    glm::vec3 direction{-0.4f, -1.0f, -0.3f}; // the way the light travels
    glm::vec3 color{1.0f, 0.96f, 0.9f};
    float intensity = 3.0f;
    glm::vec3 ambient{0.08f, 0.09f, 0.11f};
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<TextureData> textures;
    std::vector<Instance> instances;
    Camera camera;
    DirectionalLight light;

    Bounds bounds() const; // world-space, over all instances
};

// Places the camera to see the whole scene from slightly above (for files without one).
Camera frameBounds(const Bounds& bounds);

} // namespace glint::scene
