// Every bad glTF gets a clear error that names the file and the problem.
#include "core/error.h"
#include "gltf_fixtures.h"
#include "scene/gltf_loader.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

using namespace glint;
using glint::testing::loadError;

namespace {

std::string writeBroken(const std::string& name, const std::function<void(tinygltf::Model&)>& breakIt) {
    tinygltf::Model m = glint::testing::texturedCubeModel();
    breakIt(m);
    const std::string path = glint::testing::testFolder("gltf_errors_" + name) + "/" + name + ".gltf";
    glint::testing::writeModel(m, path);
    return path;
}

#define EXPECT_ERROR_MENTIONS(path, text)                                                                    \
    do {                                                                                                     \
        const std::string message = loadError(path);                                                         \
        EXPECT_NE(message.find("glTF '" + (path) + "'"), std::string::npos) << message;                      \
        EXPECT_NE(message.find(text), std::string::npos) << message;                                         \
    } while (0)

} // namespace

TEST(GltfErrors, MissingFile) {
    const std::string path = "/nonexistent/scene.gltf";
    EXPECT_ERROR_MENTIONS(path, "no such file");
}

TEST(GltfErrors, TruncatedBinary) {
    const std::string dir = glint::testing::testFolder("gltf_errors_truncated");
    const std::string path = dir + "/cube.glb";
    glint::testing::writeModel(glint::testing::texturedCubeModel(), path);
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
    const std::string message = loadError(path);
    EXPECT_NE(message.find("glTF '" + path + "'"), std::string::npos) << message;
    EXPECT_EQ(message.find("(loaded without error)"), std::string::npos);
}

TEST(GltfErrors, NotJsonAtAll) {
    const std::string path = glint::testing::testFolder("gltf_errors_garbage") + "/garbage.gltf";
    std::ofstream(path) << "this is not a glTF file {";
    const std::string message = loadError(path);
    EXPECT_NE(message.find("glTF '" + path + "'"), std::string::npos) << message;
}

TEST(GltfErrors, WrongAccessorType) {
    const std::string path =
        writeBroken("wrongtype", [](tinygltf::Model& m) { m.accessors[0].type = TINYGLTF_TYPE_VEC2; });
    EXPECT_ERROR_MENTIONS(path, "POSITION (accessor 0): type is VEC2, expected VEC3");
}

TEST(GltfErrors, IndexOutOfRange) {
    const std::string path = writeBroken("badindex", [](tinygltf::Model& m) {
        const auto& view = m.bufferViews[m.accessors[3].bufferView];
        uint16_t bad = 99;
        std::memcpy(&m.buffers[0].data[view.byteOffset + 2], &bad, 2);
    });
    EXPECT_ERROR_MENTIONS(path, "index 99 at position 1 is out of range (24 vertices)");
}

TEST(GltfErrors, MissingBufferFile) {
    const std::string path =
        writeBroken("nobuffer", [](tinygltf::Model& m) { m.buffers[0].uri = "missing.bin"; });
    // Written with embedded data, then pointed at a file that does not exist.
    std::ifstream in(path);
    std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto start = json.find("data:application/octet-stream;base64,");
    ASSERT_NE(start, std::string::npos);
    const auto end = json.find('"', start);
    json.replace(start, end - start, "missing.bin");
    std::ofstream(path) << json;
    EXPECT_ERROR_MENTIONS(path, "missing.bin");
}

TEST(GltfErrors, AccessorPastTheEndOfItsBuffer) {
    const std::string path =
        writeBroken("shortbuffer", [](tinygltf::Model& m) { m.accessors[0].count = 5000; });
    EXPECT_ERROR_MENTIONS(path, "reads past the end of buffer 0");
}

TEST(GltfErrors, NonFinitePosition) {
    const std::string path = writeBroken("nan", [](tinygltf::Model& m) {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(&m.buffers[0].data[m.bufferViews[0].byteOffset + 12 * 7], &nan, 4);
    });
    EXPECT_ERROR_MENTIONS(path, "position of vertex 7 is not finite");
}

TEST(GltfErrors, CyclicNodeGraph) {
    const std::string path = writeBroken("cycle", [](tinygltf::Model& m) {
        m.nodes[0].children = {1};
        m.nodes[1].children = {0};
        m.scenes[0].nodes = {0};
    });
    EXPECT_ERROR_MENTIONS(path, "the node graph has a cycle through node 'cube' (0)");
}

TEST(GltfErrors, UnsupportedRequiredExtension) {
    const std::string path = writeBroken("extension", [](tinygltf::Model& m) {
        m.extensionsUsed = {"KHR_draco_mesh_compression"};
        m.extensionsRequired = {"KHR_draco_mesh_compression"};
    });
    EXPECT_ERROR_MENTIONS(path,
                          "requires extension KHR_draco_mesh_compression, which glint does not support");
}

TEST(GltfErrors, NothingToDraw) {
    const std::string path = writeBroken("empty", [](tinygltf::Model& m) { m.nodes[0].mesh = -1; });
    EXPECT_ERROR_MENTIONS(path, "contains no triangles to draw");
}

TEST(GltfLoader, ReflectionMaskFollowsTheDocumentedRule) {
    const scene::GltfOptions defaults;
    EXPECT_EQ(scene::reflectionMaskFor(1.0f, 0.9f, defaults), 1.0f); // metallic
    EXPECT_EQ(scene::reflectionMaskFor(0.0f, 0.2f, defaults), 1.0f); // smooth
    EXPECT_EQ(scene::reflectionMaskFor(0.0f, 0.9f, defaults), 0.0f); // rough dielectric
    scene::GltfOptions none{2.0f, -1.0f};
    EXPECT_EQ(scene::reflectionMaskFor(1.0f, 0.0f, none), 0.0f);
}

TEST(GltfLoader, ComputesNormalsWhenMissingAndUsesTheFilesCamera) {
    const std::string path = writeBroken(
        "nonormals", [](tinygltf::Model& m) { m.meshes[0].primitives[0].attributes.erase("NORMAL"); });
    const scene::Scene s = scene::loadGltf(path);
    ASSERT_EQ(s.meshes.size(), 1u);
    for (const auto& v : s.meshes[0].vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        EXPECT_GT(glm::dot(v.normal, v.position), 0.0f) << "computed normals point outward";
    }
    EXPECT_NEAR(s.camera.position.z, 2.6f, 1e-5f);
    EXPECT_LT(s.camera.target.z, s.camera.position.z) << "glTF cameras look down -Z";
}
