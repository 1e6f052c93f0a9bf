#include "gltf_fixtures.h"

#include "core/error.h"
#include "scene/gltf_loader.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <unistd.h>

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

std::string loadError(const std::string& path) {
    try {
        scene::loadGltf(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "(loaded without error)";
}

std::string testFolder(const std::string& name) {
    const std::string dir = std::string(GLINT_TEST_OUTPUT_DIR) + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

nlohmann::json cubeDocument() {
    // One folder per process: CTest runs test cases in parallel processes.
    const std::string path = testFolder("gltf_cube_document_" + std::to_string(::getpid())) + "/cube.gltf";
    writeModel(texturedCubeModel(), path);
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

void writeDocument(const nlohmann::json& doc, const std::string& path) {
    std::ofstream(path) << doc.dump();
}

std::vector<uint8_t> glbContainer(const std::string& json, const std::vector<uint8_t>& bin) {
    std::vector<uint8_t> out;
    const auto put32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out.push_back(uint8_t(v >> (8 * i)));
    };
    std::string text = json;
    while (text.size() % 4)
        text += ' ';
    std::vector<uint8_t> data = bin;
    while (data.size() % 4)
        data.push_back(0);
    const std::size_t total = 12 + 8 + text.size() + (data.empty() ? 0 : 8 + data.size());
    put32(0x46546C67);
    put32(2);
    put32(uint32_t(total));
    put32(uint32_t(text.size()));
    put32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    if (!data.empty()) {
        put32(uint32_t(data.size()));
        put32(0x004E4942);
        out.insert(out.end(), data.begin(), data.end());
    }
    return out;
}

std::vector<uint8_t> pngHeader(uint32_t width, uint32_t height) {
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (uint32_t v : {width, height})
        for (int i = 3; i >= 0; --i)
            png.push_back(uint8_t(v >> (8 * i)));
    png.insert(png.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA
    // CRC of the IHDR chunk (type and data), as PNG readers check it.
    uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 12; i < png.size(); ++i) {
        crc ^= png[i];
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    crc ^= 0xFFFFFFFFu;
    for (int i = 3; i >= 0; --i)
        png.push_back(uint8_t(crc >> (8 * i)));
    png.insert(png.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
    return png;
}

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(bytes[i]) << 16 |
                           (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

std::string nestedArrays(int depth) {
    return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']');
}

void writeBytes(const std::vector<uint8_t>& bytes, const std::string& path) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

} // namespace glint::testing
