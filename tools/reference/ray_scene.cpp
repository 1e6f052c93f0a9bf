#include "ray_scene.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::reference {
namespace {

float srgbDecode(uint8_t value) {
    const float c = float(value) / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float fract(float x) {
    return x - std::floor(x);
}

} // namespace

float roughnessAt(const scene::Material& material, glm::vec3 p) {
    float roughness = material.roughness;
    if (material.roughnessVariation > 0.0f) {
        // Float arithmetic as the shader's, so the same tiles get the same offsets.
        const glm::vec2 tile = glm::floor(glm::vec2(p.x, p.z) / material.roughnessTileSize);
        const float h = fract(std::sin(glm::dot(tile, glm::vec2(12.9898f, 78.233f))) * 43758.5453f);
        roughness += (h * 2.0f - 1.0f) * material.roughnessVariation;
    }
    return std::clamp(roughness, 0.0f, 1.0f);
}

RayScene::RayScene(const scene::Scene& scene) : scene_(scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_)
        throw Error("Embree: rtcNewDevice failed (error " + std::to_string(int(rtcGetDeviceError(nullptr))) +
                    ")");
    rtcScene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(rtcScene_, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
        const scene::Instance& inst = scene.instances[i];
        if (inst.mesh >= scene.meshes.size())
            throw Error("scene '" + scene.name + "': instance " + std::to_string(i) + " names mesh " +
                        std::to_string(inst.mesh) + " of " + std::to_string(scene.meshes.size()));
        const scene::Mesh& mesh = scene.meshes[inst.mesh];
        if (mesh.indices.empty())
            continue;
        if (mesh.material >= scene.materials.size())
            throw Error("scene '" + scene.name + "': mesh '" + mesh.name + "' names a missing material");
        for (uint32_t index : mesh.indices)
            if (index >= mesh.vertices.size())
                throw Error("scene '" + scene.name + "': mesh '" + mesh.name + "' has an index out of range");
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(inst.transform)));
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
        auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), mesh.indices.size() / 3));
        if (!vertices || !indices)
            throw Error("Embree: cannot allocate the buffers of mesh '" + mesh.name + "'");
        Geometry geometry;
        geometry.material = mesh.material;
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
            const glm::vec4 w = inst.transform * glm::vec4(mesh.vertices[v].position, 1.0f);
            vertices[3 * v + 0] = w.x;
            vertices[3 * v + 1] = w.y;
            vertices[3 * v + 2] = w.z;
            geometry.normals.push_back(normalMatrix * mesh.vertices[v].normal);
            geometry.uvs.push_back(mesh.vertices[v].uv);
        }
        std::copy_n(mesh.indices.begin(), (mesh.indices.size() / 3) * 3, indices);
        geometry.indices.assign(mesh.indices.begin(), mesh.indices.begin() + (mesh.indices.size() / 3) * 3);
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(rtcScene_, g);
        rtcReleaseGeometry(g);
        if (geometries_.size() <= id)
            geometries_.resize(id + 1);
        geometries_[id] = std::move(geometry);
    }
    rtcCommitScene(rtcScene_);
    if (const RTCError e = rtcGetDeviceError(device_); e != RTC_ERROR_NONE)
        throw Error("Embree: building scene '" + scene.name + "' failed (error " + std::to_string(int(e)) +
                    ")");
}

RayScene::~RayScene() {
    if (rtcScene_)
        rtcReleaseScene(rtcScene_);
    if (device_)
        rtcReleaseDevice(device_);
}

glm::vec3 RayScene::albedoAt(const scene::Material& m, glm::vec2 uv) const {
    glm::vec3 color(m.baseColor);
    if (m.baseColorTexture < 0 || std::size_t(m.baseColorTexture) >= scene_.textures.size())
        return color;
    const scene::TextureData& t = scene_.textures[std::size_t(m.baseColorTexture)];
    if (t.width == 0 || t.height == 0 || t.rgba8.size() < std::size_t(t.width) * t.height * 4)
        return color;
    // Bilinear, repeat, decoded from sRGB before filtering (as an SRGB texture samples).
    const float fx = uv.x * float(t.width) - 0.5f, fy = uv.y * float(t.height) - 0.5f;
    const float x0 = std::floor(fx), y0 = std::floor(fy);
    auto texel = [&](float x, float y) {
        const auto wrap = [](float v, uint32_t n) {
            const long long i = (long long)v % (long long)n;
            return std::size_t(i < 0 ? i + n : i);
        };
        const uint8_t* p = &t.rgba8[(wrap(y, t.height) * t.width + wrap(x, t.width)) * 4];
        return glm::vec3(srgbDecode(p[0]), srgbDecode(p[1]), srgbDecode(p[2]));
    };
    const float ax = fx - x0, ay = fy - y0;
    const glm::vec3 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax);
    const glm::vec3 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax);
    return color * glm::mix(top, bottom, ay);
}

RayHit RayScene::intersect(glm::vec3 origin, glm::vec3 direction, float tNear, float tFar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x;
    rh.ray.org_y = origin.y;
    rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x;
    rh.ray.dir_y = direction.y;
    rh.ray.dir_z = direction.z;
    rh.ray.tnear = tNear;
    rh.ray.tfar = tFar;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtcScene_, &context, &rh);
    RayHit out;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return out;
    const Geometry& g = geometries_[rh.hit.geomID];
    const uint32_t* tri = &g.indices[std::size_t(rh.hit.primID) * 3];
    const float u = rh.hit.u, v = rh.hit.v, w = 1.0f - u - v;
    const scene::Material& material = scene_.materials[g.material];
    out.hit = true;
    out.distance = rh.ray.tfar;
    out.material = g.material;
    out.reflective = material.reflectionMask > 0.5f;
    SurfacePoint& s = out.surface;
    s.position = origin + direction * rh.ray.tfar;
    const glm::vec3 interpolated = w * g.normals[tri[0]] + u * g.normals[tri[1]] + v * g.normals[tri[2]];
    glm::vec3 n = glm::normalize(interpolated);
    glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    if (glm::dot(ng, n) < 0.0f) // orient the face like its vertex normals: that side is "front"
        ng = -ng;
    if (glm::dot(ng, direction) > 0.0f) { // the back side faces the ray: two-sided, as sceneNormal()
        n = -n;
        ng = -ng;
    }
    s.normal = n;
    out.geometricNormal = ng;
    s.albedo = albedoAt(material, w * g.uvs[tri[0]] + u * g.uvs[tri[1]] + v * g.uvs[tri[2]]);
    s.metallic = material.metallic;
    s.roughness = roughnessAt(material, s.position);
    return out;
}

} // namespace glint::reference
