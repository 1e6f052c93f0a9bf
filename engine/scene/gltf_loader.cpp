#include "scene/gltf_loader.h"

#include "core/error.h"
#include "core/log.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_container.h"
#include "scene/gltf_error.h"
#include "scene/gltf_files.h"
#include "scene/gltf_images.h"
#include "scene/gltf_limits.h"
#include "scene/gltf_schema.h"

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>

namespace glint::scene {
namespace {

using gltf::fail;

bool finite(const glm::mat4& m) {
    for (int i = 0; i < 16; ++i)
        if (!std::isfinite(glm::value_ptr(m)[i]))
            return false;
    return true;
}

glm::mat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = static_cast<float>(node.matrix[i]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                      float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3)
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

TextureData convertImage(const std::string& path, const tinygltf::Image& image, int index) {
    if (image.image.empty() || image.width <= 0 || image.height <= 0)
        fail(path, "image " + std::to_string(index) + " ('" + image.uri + "') has no pixels (missing file?)");
    if (image.bits != 8)
        fail(path, "image " + std::to_string(index) + " has " + std::to_string(image.bits) +
                       "-bit channels; only 8-bit images are supported");
    TextureData t;
    t.name = image.name.empty() ? image.uri : image.name;
    t.width = uint32_t(image.width);
    t.height = uint32_t(image.height);
    const std::size_t texels = std::size_t(t.width) * t.height;
    const auto c = static_cast<std::size_t>(image.component);
    if (c < 1 || c > 4 || image.image.size() < texels * c)
        fail(path, "image " + std::to_string(index) + " has an unexpected pixel layout");
    t.rgba8.resize(texels * 4);
    for (std::size_t i = 0; i < texels; ++i) {
        const uint8_t* src = &image.image[i * c];
        uint8_t* dst = &t.rgba8[i * 4];
        dst[0] = src[0];
        dst[1] = c >= 3 ? src[1] : src[0];
        dst[2] = c >= 3 ? src[2] : src[0];
        dst[3] = c == 4 ? src[3] : (c == 2 ? src[1] : 255);
    }
    return t;
}

std::vector<glm::vec3> computeNormals(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& idx) {
    std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
        const glm::vec3 face =
            glm::cross(p[idx[i + 1]] - p[idx[i]], p[idx[i + 2]] - p[idx[i]]); // area-weighted
        for (int k = 0; k < 3; ++k)
            n[idx[i + k]] += face;
    }
    for (auto& v : n)
        v = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0, 1, 0);
    return n;
}

struct Loader {
    const std::string& path;
    const tinygltf::Model& model;
    const GltfOptions& options;
    Scene scene;
    std::vector<std::vector<uint32_t>> meshPrimitives; // glTF mesh -> our meshes
    std::optional<Camera> camera;
    std::uint64_t geometryBytes = 0; // against kMaxGeometryBytes

    struct Frame {
        int node;
        glm::mat4 world;
        std::size_t nextChild;
        int depth;
    };

    void loadMaterials() {
        for (std::size_t i = 0; i < model.images.size(); ++i)
            scene.textures.push_back(convertImage(path, model.images[i], int(i)));
        for (const tinygltf::Material& m : model.materials) {
            Material out;
            out.name = m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4)
                out.baseColor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                          pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
            out.metallic = float(pbr.metallicFactor);
            out.roughness = float(pbr.roughnessFactor);
            if (pbr.baseColorTexture.index >= 0) {
                if (pbr.baseColorTexture.index >= int(model.textures.size()))
                    fail(path, "material '" + m.name + "' uses texture " +
                                   std::to_string(pbr.baseColorTexture.index) + ", which does not exist");
                const int source = model.textures[pbr.baseColorTexture.index].source;
                if (source < 0 || source >= int(scene.textures.size()))
                    fail(path, "texture " + std::to_string(pbr.baseColorTexture.index) + " has no image");
                out.baseColorTexture = source;
            }
            out.reflectionMask = reflectionMaskFor(out.metallic, out.roughness, options);
            scene.materials.push_back(out);
        }
        // Primitives without a material use the glTF default material.
        Material fallback;
        fallback.name = "default";
        fallback.metallic = 1.0f;
        fallback.roughness = 1.0f;
        fallback.reflectionMask = reflectionMaskFor(1.0f, 1.0f, options);
        scene.materials.push_back(fallback);
    }

    void loadMeshes() {
        meshPrimitives.resize(model.meshes.size());
        for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
            const tinygltf::Mesh& mesh = model.meshes[mi];
            for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
                const tinygltf::Primitive& prim = mesh.primitives[pi];
                const std::string where = "glTF '" + path + "': mesh '" + mesh.name + "' (" +
                                          std::to_string(mi) + ") primitive " + std::to_string(pi);
                if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
                    logger()->warn("{}: mode {} is not triangles; skipped", where, prim.mode);
                    continue;
                }
                auto pos = prim.attributes.find("POSITION");
                if (pos == prim.attributes.end())
                    throw Error(where + ": has no POSITION attribute");
                const auto positions = gltf::readVec3(model, pos->second, where + " POSITION");
                for (std::size_t v = 0; v < positions.size(); ++v)
                    if (!std::isfinite(positions[v].x) || !std::isfinite(positions[v].y) ||
                        !std::isfinite(positions[v].z))
                        throw Error(where + ": position of vertex " + std::to_string(v) + " is not finite");
                geometryBytes += positions.size() * sizeof(Vertex);
                std::vector<uint32_t> indices;
                if (prim.indices >= 0) {
                    indices = gltf::readIndices(model, prim.indices, where + " indices");
                    for (std::size_t k = 0; k < indices.size(); ++k)
                        if (indices[k] >= positions.size())
                            throw Error(where + ": index " + std::to_string(indices[k]) + " at position " +
                                        std::to_string(k) + " is out of range (" +
                                        std::to_string(positions.size()) + " vertices)");
                } else {
                    for (uint32_t k = 0; k < positions.size(); ++k)
                        indices.push_back(k);
                }
                geometryBytes += indices.size() * sizeof(uint32_t);
                if (geometryBytes > gltf::kMaxGeometryBytes)
                    throw Error(where + ": the file's meshes together exceed glint's limit of " +
                                std::to_string(gltf::kMaxGeometryBytes >> 20) +
                                " MiB of vertices and indices");
                if (indices.size() % 3 != 0)
                    throw Error(where + ": " + std::to_string(indices.size()) +
                                " indices is not a whole number of triangles");
                std::vector<glm::vec3> normals;
                if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
                    normals = gltf::readVec3(model, n->second, where + " NORMAL");
                    if (normals.size() != positions.size())
                        throw Error(where + ": NORMAL and POSITION counts differ");
                } else {
                    normals = computeNormals(positions, indices);
                }
                std::vector<glm::vec2> uvs(positions.size(), glm::vec2(0.0f));
                if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
                    uvs = gltf::readVec2(model, t->second, where + " TEXCOORD_0");
                    if (uvs.size() != positions.size())
                        throw Error(where + ": TEXCOORD_0 and POSITION counts differ");
                }
                Mesh out;
                out.name = mesh.name;
                if (prim.material >= int(model.materials.size()))
                    throw Error(where + ": material " + std::to_string(prim.material) + " does not exist");
                out.material =
                    prim.material >= 0 ? uint32_t(prim.material) : uint32_t(scene.materials.size() - 1);
                for (std::size_t v = 0; v < positions.size(); ++v)
                    out.vertices.push_back({positions[v], normals[v], uvs[v]});
                out.indices = std::move(indices);
                scene.meshes.push_back(std::move(out));
                meshPrimitives[mi].push_back(uint32_t(scene.meshes.size() - 1));
            }
        }
    }

    std::string nodeName(int node) const {
        return "node '" + model.nodes[node].name + "' (" + std::to_string(node) + ")";
    }

    void useCamera(const tinygltf::Node& n, const glm::mat4& world) {
        if (n.camera >= int(model.cameras.size()))
            fail(path,
                 "node '" + n.name + "' uses camera " + std::to_string(n.camera) + ", which does not exist");
        const tinygltf::Camera& c = model.cameras[n.camera];
        if (c.type != "perspective")
            return;
        if (!(c.perspective.yfov > 0.0 && c.perspective.yfov < 3.14159) || !(c.perspective.znear > 0.0))
            fail(path, "camera " + std::to_string(n.camera) + " needs 0 < yfov < pi and znear > 0");
        if (glm::length(glm::vec3(world[2])) == 0.0f || glm::length(glm::vec3(world[1])) == 0.0f)
            fail(path, "the node of camera " + std::to_string(n.camera) +
                           " has a degenerate (zero-scale) transform");
        Camera cam;
        cam.position = glm::vec3(world[3]);
        cam.target = cam.position - glm::normalize(glm::vec3(world[2])); // glTF cameras look down -Z
        cam.up = glm::normalize(glm::vec3(world[1]));
        cam.verticalFov = float(c.perspective.yfov);
        cam.nearPlane = float(c.perspective.znear);
        cam.farPlane = c.perspective.zfar > 0 ? float(c.perspective.zfar) : 0.0f;
        camera = cam;
    }

    void enter(int node, glm::mat4 parent, int depth, std::vector<Frame>& stack,
               std::vector<uint8_t>& state) {
        if (node < 0 || node >= int(model.nodes.size()))
            fail(path, "node " + std::to_string(node) + " does not exist");
        if (state[node] == 1)
            fail(path, "the node graph has a cycle through " + nodeName(node));
        if (state[node] == 2)
            fail(path, nodeName(node) + " has two parents");
        if (depth > gltf::kMaxNodeDepth)
            fail(path, "the node hierarchy is deeper than " + std::to_string(gltf::kMaxNodeDepth) +
                           " levels (at " + nodeName(node) + ")");
        state[node] = 1;
        const tinygltf::Node& n = model.nodes[node];
        const glm::mat4 world = parent * localTransform(n);
        if (!finite(world))
            fail(path, nodeName(node) + " has a transform that is not finite");
        if (n.mesh >= 0) {
            if (n.mesh >= int(model.meshes.size()))
                fail(path,
                     "node '" + n.name + "' uses mesh " + std::to_string(n.mesh) + ", which does not exist");
            for (uint32_t m : meshPrimitives[n.mesh])
                scene.instances.push_back({m, world});
        }
        if (n.camera >= 0 && !camera)
            useCamera(n, world);
        stack.push_back({node, world, 0, depth});
    }

    // Depth-first over an explicit stack: a deep hierarchy in the file cannot overflow ours.
    void visitTree(int root, std::vector<uint8_t>& state) {
        std::vector<Frame> stack;
        enter(root, glm::mat4(1.0f), 1, stack, state);
        while (!stack.empty()) {
            Frame& top = stack.back();
            const std::vector<int>& children = model.nodes[top.node].children;
            if (top.nextChild < children.size()) {
                const int child = children[top.nextChild++];
                enter(child, top.world, top.depth + 1, stack, state); // by value: push_back may reallocate
            } else {
                state[top.node] = 2;
                stack.pop_back();
            }
        }
    }

    void loadNodes() {
        std::vector<uint8_t> state(model.nodes.size(), 0); // 0 unvisited, 1 on the stack, 2 done
        std::vector<int> roots;
        if (!model.scenes.empty()) {
            const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
            if (s >= int(model.scenes.size()))
                fail(path, "default scene " + std::to_string(s) + " does not exist");
            roots = model.scenes[s].nodes;
        } else {
            std::vector<bool> isChild(model.nodes.size(), false);
            for (const auto& n : model.nodes)
                for (int c : n.children)
                    if (c >= 0 && c < int(isChild.size()))
                        isChild[c] = true;
            for (int i = 0; i < int(model.nodes.size()); ++i)
                if (!isChild[i])
                    roots.push_back(i);
            if (roots.empty() && !model.nodes.empty())
                fail(path, "the node graph has a cycle (every node is some node's child)");
        }
        for (int r : roots)
            visitTree(r, state);
    }
};

} // namespace

float reflectionMaskFor(float metallic, float roughness, const GltfOptions& options) {
    return metallic >= options.reflectiveMetallic || roughness <= options.reflectiveRoughness ? 1.0f : 0.0f;
}

Scene loadGltf(const std::string& path, const GltfOptions& options) {
    std::vector<uint8_t> bytes;
    std::string problem;
    if (!gltf::readRegularFile(path, bytes, problem))
        fail(path, problem);
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    return loadGltfFromMemory(bytes, path, folder.empty() ? "." : folder.string(), options);
}

Scene loadGltfFromMemory(const std::vector<uint8_t>& bytes, const std::string& path,
                         const std::string& folder, const GltfOptions& options) {
    if (bytes.size() > gltf::kMaxFileBytes)
        fail(path, "is larger than the " + std::to_string(gltf::kMaxFileBytes >> 20) + " MiB limit");
    const gltf::Container container = gltf::inspectContainer(bytes, path);
    const std::string base = gltf::canonicalFolder(folder);
    if (base.empty())
        fail(path, "its folder cannot be resolved");
    gltf::validateDocument(container.json, path, base);

    tinygltf::TinyGLTF gltf;
    gltf.SetFsCallbacks(gltf::confinedCallbacks(base));
    tinygltf::Model model;
    gltf::ImageLoadContext images{&model};
    gltf.SetImageLoader(gltf::decodeImage, &images);
    std::string err, warn;
    const bool ok =
        container.binary
            ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base)
            : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                       unsigned(bytes.size()), base);
    if (!warn.empty())
        logger()->warn("glTF '{}': {}", path, warn);
    if (!ok)
        fail(path, err.empty() ? "cannot be parsed" : err);
    for (const std::string& ext : model.extensionsRequired)
        fail(path, "requires extension " + ext + ", which glint does not support");

    Loader loader{path, model, options, {}, {}, {}};
    loader.scene.name = std::filesystem::path(path).filename().string();
    loader.loadMaterials();
    loader.loadMeshes();
    loader.loadNodes();
    Scene& scene = loader.scene;
    std::size_t triangles = 0;
    for (const Instance& i : scene.instances)
        triangles += scene.meshes[i.mesh].indices.size() / 3;
    if (triangles == 0)
        fail(path, "contains no triangles to draw");
    const Bounds b = scene.bounds();
    if (loader.camera) {
        scene.camera = *loader.camera;
        if (scene.camera.farPlane <= scene.camera.nearPlane) // infinite projection in the file
            scene.camera.farPlane = scene.camera.nearPlane + glm::length(b.max - b.min) * 4.0f + 100.0f;
    } else {
        scene.camera = frameBounds(b);
    }
    // Light from above and behind the camera, whatever the file's scale.
    scene.light.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.5f));
    return scene;
}

} // namespace glint::scene
