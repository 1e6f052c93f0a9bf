// Crafted, hostile glTF files (issue 15): each gets a clear error naming the file and the
// problem; none crashes, reads out of bounds, blocks, or opens anything outside its folder.
#include "core/error.h"
#include "gltf_fixtures.h"
#include "scene/gltf_limits.h"
#include "scene/gltf_loader.h"

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <future>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace glint;
using glint::testing::cubeDocument;
using glint::testing::loadError;
using nlohmann::json;

namespace {

// Writes the cube document after `breakIt` into a fresh folder; returns the scene path.
std::string craft(const std::string& name, const std::function<void(json&)>& breakIt) {
    json doc = cubeDocument();
    breakIt(doc);
    const std::string path = glint::testing::testFolder("gltf_hostile_" + name) + "/" + name + ".gltf";
    glint::testing::writeDocument(doc, path);
    return path;
}

#define EXPECT_ERROR(path, text)                                                                             \
    do {                                                                                                     \
        const std::string message = loadError(path);                                                         \
        EXPECT_NE(message.find("glTF '" + std::string(path) + "'"), std::string::npos) << message;           \
        EXPECT_NE(message.find(text), std::string::npos) << message;                                         \
    } while (0)

} // namespace

TEST(GltfHostile, AccessorSizeOverflowIsCaught) {
    // stride * (count - 1) wraps 64 bits: the old check passed and the copy read far out of bounds.
    const std::string path = craft("overflow", [](json& d) {
        d["bufferViews"][0]["byteStride"] = 252;
        d["accessors"][0]["count"] = uint64_t(1) << 53; // the largest count glint accepts from JSON
    });
    EXPECT_ERROR(path, "POSITION (accessor 0): reads past the end of buffer 0");
}

TEST(GltfHostile, OffsetsBeyondJsonIntegerRangeAreRejected) {
    const std::string path =
        craft("hugeoffset", [](json& d) { d["accessors"][0]["byteOffset"] = 1.8446744073709552e19; });
    EXPECT_ERROR(path, "accessors[0].byteOffset must be a non-negative integer");
}

TEST(GltfHostile, BufferViewPastItsBufferIsCaught) {
    const std::string path =
        craft("viewpastbuffer", [](json& d) { d["bufferViews"][0]["byteOffset"] = 1u << 30; });
    EXPECT_ERROR(path, "reads past the end of buffer 0");
}

TEST(GltfHostile, DeepNodeChainIsRejectedWithoutRecursion) {
    const int depth = 100000; // deep enough to overflow any recursive traversal's stack
    const std::string path = craft("deepnodes", [&](json& d) {
        json nodes = json::array();
        for (int i = 0; i < depth; ++i)
            nodes.push_back(i + 1 < depth ? json{{"children", {i + 1}}} : json{{"mesh", 0}});
        d["nodes"] = nodes;
        d["scenes"][0]["nodes"] = {0};
    });
    EXPECT_ERROR(path, "the node hierarchy is deeper than " + std::to_string(scene::gltf::kMaxNodeDepth) +
                           " levels");
}

TEST(GltfHostile, NodeChainWithinTheLimitLoads) {
    const std::string path = craft("chain", [](json& d) {
        json nodes = json::array();
        for (int i = 0; i < 1000; ++i)
            nodes.push_back(i + 1 < 1000 ? json{{"children", {i + 1}}} : json{{"mesh", 0}});
        d["nodes"] = nodes;
        d["scenes"][0]["nodes"] = {0};
    });
    EXPECT_EQ(scene::loadGltf(path).instances.size(), 1u);
}

TEST(GltfHostile, NodeCycleBelowTheRootIsReported) {
    const std::string path = craft("cycle2", [](json& d) {
        d["nodes"] = {json{{"children", {1}}}, json{{"children", {2}}, {"mesh", 0}}, json{{"children", {1}}}};
        d["scenes"][0]["nodes"] = {0};
    });
    EXPECT_ERROR(path, "the node graph has a cycle through node '' (1)");
}

TEST(GltfHostile, ImageBufferViewOutsideItsBufferIsRejectedBeforeDecoding) {
    const std::string path = craft("imageview", [](json& d) {
        d["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 100000000}, {"byteLength", 64}});
        d["images"][0] = {{"bufferView", int(d["bufferViews"].size()) - 1}, {"mimeType", "image/png"}};
    });
    EXPECT_ERROR(path, "is not inside buffer 0");
}

TEST(GltfHostile, DeeplyNestedExtrasAreRejectedBeforeParsing) {
    const std::string dir = glint::testing::testFolder("gltf_hostile_extras");
    json doc = cubeDocument();
    doc["extras"] = "PLACEHOLDER";
    std::string text = doc.dump();
    text.replace(text.find("\"PLACEHOLDER\""), 13, glint::testing::nestedArrays(200000));
    const std::string path = dir + "/extras.gltf";
    std::ofstream(path) << text;
    EXPECT_ERROR(path, "JSON is nested deeper than 128 levels");
    // The same JSON inside a binary container.
    const std::string glb = dir + "/extras.glb";
    glint::testing::writeBytes(glint::testing::glbContainer(text, {}), glb);
    EXPECT_ERROR(glb, "JSON is nested deeper than 128 levels");
}

// A file next to the scene's folder that the scene must neither read nor describe.
class GltfUriConfinement : public ::testing::Test {
protected:
    void SetUp() override {
        root = glint::testing::testFolder(std::string("gltf_hostile_uris_") +
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(root + "/scene");
        std::ofstream(root + "/secret.bin", std::ios::binary) << std::string(12345, 'x');
    }
    std::string withBufferUri(const std::string& uri) {
        json doc = cubeDocument();
        doc["buffers"][0]["uri"] = uri;
        const std::string path = root + "/scene/scene.gltf";
        glint::testing::writeDocument(doc, path);
        return path;
    }
    void expectOutside(const std::string& uri, const std::string& problem) {
        const std::string path = withBufferUri(uri);
        const std::string message = loadError(path);
        EXPECT_NE(message.find("glTF '" + path + "'"), std::string::npos) << message;
        EXPECT_NE(message.find("buffers[0].uri '" + uri + "'"), std::string::npos) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << message;
        EXPECT_EQ(message.find("12345"), std::string::npos)
            << "the error reveals the outside file's size: " << message;
    }
    std::string root;
};

TEST_F(GltfUriConfinement, DotDotIsRefused) {
    expectOutside("../secret.bin", "points outside the scene's folder");
}

TEST_F(GltfUriConfinement, PercentEncodedDotDotIsRefused) {
    expectOutside("%2e%2e/secret.bin", "points outside the scene's folder");
    expectOutside("sub/%2E%2E/%2e%2E/secret.bin", "points outside the scene's folder");
}

TEST_F(GltfUriConfinement, AbsolutePathsAndSchemesAreRefused) {
    expectOutside(root + "/secret.bin", "is an absolute path");
    expectOutside("%2Fetc%2Fpasswd", "is an absolute path");
    expectOutside("file:///etc/passwd", "URI schemes are not supported");
}

TEST_F(GltfUriConfinement, SymlinkOutOfTheFolderIsRefused) {
    std::filesystem::create_symlink("../secret.bin", root + "/scene/link.bin");
    expectOutside("link.bin", "points outside the scene's folder (through a symbolic link)");
}

TEST_F(GltfUriConfinement, FifoIsRefusedWithoutBlocking) {
    const std::string fifo = root + "/scene/pipe.bin";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    auto result = std::async(std::launch::async, [&] { return loadError(withBufferUri("pipe.bin")); });
    if (result.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
        const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK); // unblock the reader so the test can end
        ADD_FAILURE() << "the loader blocked on a FIFO";
        if (fd >= 0)
            ::close(fd);
    }
    const std::string message = result.get();
    EXPECT_NE(message.find("buffers[0].uri 'pipe.bin': not a regular file"), std::string::npos) << message;
}

TEST_F(GltfUriConfinement, DirectoryAndMissingFilesAreNamed) {
    std::filesystem::create_directories(root + "/scene/data.bin");
    EXPECT_NE(loadError(withBufferUri("data.bin")).find("buffers[0].uri 'data.bin': is a directory"),
              std::string::npos);
    EXPECT_NE(loadError(withBufferUri("nothere.bin")).find("buffers[0].uri 'nothere.bin': no such file"),
              std::string::npos);
}

TEST_F(GltfUriConfinement, FilesInsideTheFolderStillLoad) {
    const std::vector<unsigned char> data = glint::testing::texturedCubeModel().buffers[0].data;
    glint::testing::writeBytes(std::vector<uint8_t>(data.begin(), data.end()), root + "/scene/cube data.bin");
    std::filesystem::create_directories(root + "/scene/sub");
    for (const char* uri : {"cube%20data.bin", "sub/../cube%20data.bin", "./cube+data.bin"})
        EXPECT_EQ(scene::loadGltf(withBufferUri(uri)).meshes.size(), 1u) << uri;
}

TEST(GltfHostile, DeclaredHugeImageIsRejectedBeforeDecoding) {
    const std::string path = craft("hugeimage", [](json& d) {
        d["images"][0]["uri"] =
            "data:image/png;base64," + glint::testing::base64(glint::testing::pngHeader(20000, 20000));
    });
    EXPECT_ERROR(path, "image 0 'checker': is 20000x20000, larger than glint's limit");
}

TEST(GltfHostile, NonImageDataIsRejected) {
    const std::string path = craft("notanimage", [](json& d) {
        d["images"][0]["uri"] =
            "data:image/png;base64," + glint::testing::base64({'G', 'I', 'F', '8', '9', 'a'});
    });
    EXPECT_ERROR(path, "is neither PNG nor JPEG");
}

TEST(GltfHostile, WrongJsonTypesNameTheProperty) {
    EXPECT_ERROR(
        craft("type1", [](json& d) { d["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = "0.5"; }),
        "materials[0].pbrMetallicRoughness.metallicFactor must be a number, not a string");
    EXPECT_ERROR(craft("type2", [](json& d) { d["nodes"][0]["children"] = "1"; }),
                 "nodes[0].children must be an array of indices, not a string");
    EXPECT_ERROR(craft("type3",
                       [](json& d) {
                           d["nodes"][0]["translation"] = {1, 2};
                       }),
                 "nodes[0].translation must be an array of 3 numbers");
    EXPECT_ERROR(craft("type4", [](json& d) { d["accessors"][1]["bufferView"] = -1; }),
                 "accessors[1].bufferView must be a non-negative integer index");
    EXPECT_ERROR(craft("type5", [](json& d) { d["meshes"] = json::object(); }),
                 "meshes must be an array, not an object");
    EXPECT_ERROR(craft("type7",
                       [](json& d) {
                           d["nodes"][0]["translation"] = {1e300, 0, 0};
                       }),
                 "nodes[0].translation[0] is outside the range of a 32-bit float");
    EXPECT_ERROR(craft("type6", [](json& d) { d["materials"][0]["doubleSided"] = 1; }),
                 "materials[0].doubleSided must be a boolean, not a number");
}

TEST(GltfHostile, NormalTextureWithoutIndexIsRejected) {
    EXPECT_ERROR(craft("normaltex",
                       [](json& d) {
                           d["materials"][0]["normalTexture"] = {{"scale", 1.0}};
                       }),
                 "materials[0].normalTexture: 'index' is required");
}

TEST(GltfHostile, GltfOneIsNamedAsUnsupported) {
    EXPECT_ERROR(craft("v1", [](json& d) { d["asset"]["version"] = "1.0"; }), "glTF 1.0 is not supported");
    EXPECT_ERROR(craft("v1dict",
                       [](json& d) {
                           d.erase("asset");
                           d["meshes"] = {{"mesh0", json::object()}};
                       }),
                 "glTF 1.0 is not supported");
    std::vector<uint8_t> glb1 = glint::testing::glbContainer(cubeDocument().dump(), {});
    glb1[4] = 1; // container version 1
    const std::string path = glint::testing::testFolder("gltf_hostile_glb1") + "/old.glb";
    glint::testing::writeBytes(glb1, path);
    EXPECT_ERROR(path, "glTF 1.0 is not supported");
}

TEST(GltfHostile, FileTypeComesFromTheMagicNotTheExtension) {
    const std::string dir = glint::testing::testFolder("gltf_hostile_magic");
    glint::testing::writeModel(glint::testing::texturedCubeModel(), dir + "/cube.glb");
    std::filesystem::copy_file(dir + "/cube.glb", dir + "/CUBE.GLB");
    std::filesystem::copy_file(dir + "/cube.glb", dir + "/cube");
    glint::testing::writeDocument(cubeDocument(), dir + "/json.glb"); // JSON text behind a .glb name
    for (const char* name : {"CUBE.GLB", "cube", "json.glb"})
        EXPECT_EQ(scene::loadGltf(dir + "/" + name).meshes.size(), 1u) << name;
}

TEST(GltfHostile, DegenerateCameraTransformIsRejected) {
    EXPECT_ERROR(craft("zerocam",
                       [](json& d) {
                           d["nodes"][1]["scale"] = {0, 0, 0};
                       }),
                 "the node of camera 0 has a degenerate (zero-scale) transform");
}

TEST(GltfHostile, NulPaddedBinaryJsonChunkLoads) {
    const std::string text = cubeDocument().dump();
    std::vector<uint8_t> glb = glint::testing::glbContainer(text + std::string(3, '\0'), {});
    const std::string path = glint::testing::testFolder("gltf_hostile_nulpad") + "/pad.glb";
    glint::testing::writeBytes(glb, path);
    EXPECT_EQ(scene::loadGltf(path).meshes.size(), 1u);
}

TEST(GltfHostile, TruncatedBinaryContainerIsNamed) {
    std::vector<uint8_t> glb = glint::testing::glbContainer(cubeDocument().dump(), {1, 2, 3, 4});
    glb.resize(glb.size() - 2);
    const std::string path = glint::testing::testFolder("gltf_hostile_trunc") + "/t.glb";
    glint::testing::writeBytes(glb, path);
    EXPECT_ERROR(path, "is truncated");
}

TEST(GltfHostile, DirectoryAndDeviceAsTheSceneAreNamed) {
    const std::string dir = glint::testing::testFolder("gltf_hostile_dir");
    EXPECT_ERROR(dir, "is a directory");
    EXPECT_ERROR("/dev/zero", "not a regular file");
    EXPECT_ERROR("/nonexistent/scene.gltf", "no such file");
}
