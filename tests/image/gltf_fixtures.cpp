#include "gltf_fixtures.h"

#include "core/error.h"

#include <cstring>
#include <filesystem>
#include <glm/glm.hpp>

#ifndef GLINT_TEST_OUTPUT_DIR
#error "GLINT_TEST_OUTPUT_DIR must name a writable folder"
#endif

namespace glint::testing {
namespace {

template <class T> int appendView(tinygltf::Model& m, const std::vector<T>& data, int target) {
    auto& bytes = m.buffers[0].data;
    const std::size_t offset = bytes.size();
    bytes.resize(offset + data.size() * sizeof(T));
    std::memcpy(bytes.data() + offset, data.data(), data.size() * sizeof(T));
    while (bytes.size() % 4)
        bytes.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    m.bufferViews.push_back(view);
    return int(m.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& m, int view, int componentType, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
}

} // namespace

tinygltf::Model texturedCubeModel() {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint16_t> indices;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int face = 0; face < 6; ++face) {
        const glm::vec3 n = axes[face / 2] * (face % 2 ? -1.0f : 1.0f);
        const glm::vec3 u = axes[(face / 2 + 1) % 3] * (face % 2 ? -1.0f : 1.0f);
        const glm::vec3 v = glm::cross(n, u);
        const auto base = uint16_t(positions.size());
        const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (const glm::vec2& c : corners) {
            positions.push_back(n * 0.5f + u * (c.x - 0.5f) + v * (c.y - 0.5f));
            normals.push_back(n);
            uvs.push_back(c);
        }
        indices.insert(indices.end(), {base, uint16_t(base + 1), uint16_t(base + 2), base, uint16_t(base + 2),
                                       uint16_t(base + 3)});
    }
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "glint tests";
    m.buffers.emplace_back();
    const int pos = addAccessor(m, appendView(m, positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, positions.size());
    m.accessors[pos].minValues = {-0.5, -0.5, -0.5};
    m.accessors[pos].maxValues = {0.5, 0.5, 0.5};
    const int nrm = addAccessor(m, appendView(m, normals, TINYGLTF_TARGET_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
    const int uv = addAccessor(m, appendView(m, uvs, TINYGLTF_TARGET_ARRAY_BUFFER),
                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, uvs.size());
    const int idx = addAccessor(m, appendView(m, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, indices.size());

    tinygltf::Image image;
    image.name = "checker";
    image.width = image.height = 32;
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image.mimeType = "image/png";
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool red = (x / 8 + y / 8) % 2 == 0;
            image.image.insert(image.image.end(),
                               {uint8_t(red ? 230 : 20), 20, uint8_t(red ? 20 : 230), 255});
        }
    m.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
    m.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    m.textures.push_back(texture);
    tinygltf::Material material;
    material.name = "checker";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.9;
    m.materials.push_back(material);

    tinygltf::Primitive prim;
    prim.attributes = {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}};
    prim.indices = idx;
    prim.material = 0;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = "cube";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    tinygltf::Camera camera;
    camera.type = "perspective";
    camera.perspective.yfov = 0.8;
    camera.perspective.znear = 0.1;
    camera.perspective.zfar = 100.0;
    camera.perspective.aspectRatio = 16.0 / 9.0;
    m.cameras.push_back(camera);

    tinygltf::Node cubeNode;
    cubeNode.name = "cube";
    cubeNode.mesh = 0;
    cubeNode.rotation = {0.2418448, 0.2418448, 0.0, 0.9396926}; // 40 degrees about (1,1,0): three faces show
    tinygltf::Node cameraNode;
    cameraNode.name = "camera";
    cameraNode.camera = 0;
    cameraNode.translation = {0.0, 0.0, 2.6};
    m.nodes = {cubeNode, cameraNode};
    tinygltf::Scene scene;
    scene.nodes = {0, 1};
    m.scenes.push_back(scene);
    m.defaultScene = 0;
    return m;
}

void writeModel(const tinygltf::Model& model, const std::string& path) {
    tinygltf::TinyGLTF writer;
    const bool binary = std::filesystem::path(path).extension() == ".glb";
    if (!writer.WriteGltfSceneToFile(&model, path, true, true, true, binary))
        throw Error("test could not write glTF '" + path + "'");
}

std::string testFolder(const std::string& name) {
    const std::string dir = std::string(GLINT_TEST_OUTPUT_DIR) + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace glint::testing
