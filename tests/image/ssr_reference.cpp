#include "ssr_reference.h"

#include "io/image_convert.h"

#include <algorithm>
#include <cmath>

namespace glint::testing {
namespace {

struct Grid {
    const gpu::HostImage& depth;
    glm::vec2 size;
    float depthAt(glm::vec2 uv) const {
        const int x = std::clamp(int(uv.x * size.x), 0, int(size.x) - 1);
        const int y = std::clamp(int(uv.y * size.y), 0, int(size.y) - 1);
        return *depth.texel<float>(uint32_t(x), uint32_t(y));
    }
};

} // namespace

std::optional<ReferenceRay> referenceRay(const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                         const scene::FrameUniforms& frame, uint32_t px, uint32_t py) {
    float nm[4];
    io::texelAsFloat4(normalMask, px, py, nm);
    if (nm[3] == 0.0f)
        return std::nullopt;
    const glm::vec2 size{float(depth.width), float(depth.height)};
    const glm::vec3 normalVS =
        glm::vec3(frame.view * glm::vec4(glm::normalize(glm::vec3(nm[0], nm[1], nm[2])), 0.0f));
    const float sampleDepth = *depth.texel<float>(px, py);
    const glm::vec4 positionCS((glm::vec2(float(px), float(py)) + 0.5f) / size * 2.0f - 1.0f, sampleDepth,
                               1.0f);
    glm::vec4 positionVS = frame.inverseProjection * positionCS;
    positionVS /= positionVS.w;
    const glm::vec3 cameraToSample = glm::normalize(glm::vec3(positionVS));
    const glm::vec4 reflectionVS(glm::reflect(cameraToSample, normalVS), 0.0f);
    glm::vec4 endVS = positionVS + reflectionVS * 1000.0f;
    endVS /= (endVS.z > 0.0f ? -endVS.z : 1.0f);
    glm::vec4 endCS = frame.projection * glm::vec4(glm::vec3(endVS), 1.0f);
    endCS /= endCS.w;
    const glm::vec3 directionCS = glm::normalize(glm::vec3(endCS - positionCS));
    ReferenceRay ray;
    ray.position = glm::vec3(glm::vec2(positionCS) * 0.5f + 0.5f, positionCS.z);
    ray.direction = glm::vec3(glm::vec2(directionCS) * 0.5f, directionCS.z);
    const glm::vec3 p = ray.position, d = ray.direction;
    float dist = d.x >= 0.0f ? (1.0f - p.x) / d.x : -p.x / d.x;
    dist = std::min(dist, d.y < 0.0f ? -p.y / d.y : (1.0f - p.y) / d.y);
    dist = std::min(dist, d.z > 0.0f ? (1.0f - p.z) / d.z : d.z < 0.0f ? -p.z / d.z : 1e30f);
    ray.maxDistance = dist;
    return ray;
}

std::vector<ReferenceHit> traceReference(const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                         const scene::FrameUniforms& frame,
                                         const passes::SsrSettings& settings) {
    const uint32_t w = depth.width, h = depth.height;
    const Grid grid{depth, glm::vec2(float(w), float(h))};
    std::vector<ReferenceHit> out(std::size_t(w) * h);
    for (uint32_t py = 0; py < h; ++py)
        for (uint32_t px = 0; px < w; ++px) {
            ReferenceHit& result = out[std::size_t(py) * w + px];
            const auto ray = referenceRay(depth, normalMask, frame, px, py);
            if (!ray)
                continue;
            result.status = passes::SsrStatus::NotTraced;
            if (!(ray->direction.z > 0.0f))
                continue;
            const glm::vec3 p = ray->position, d = ray->direction;
            const float dist = ray->maxDistance;
            // setUpLinearTrace
            const glm::vec3 end = p + d * dist;
            glm::vec3 dp = end - p;
            const glm::ivec2 startPixel(glm::vec2(p) * grid.size);
            const glm::ivec2 endPixel(glm::vec2(end) * grid.size);
            const glm::ivec2 dp2 = endPixel - startPixel;
            const int maxDist = std::max(std::abs(dp2.x), std::abs(dp2.y));
            const glm::vec3 step = dp / float(std::max(maxDist, 1));
            const glm::vec3 start = p + step;
            const int limit = std::min(maxDist, settings.maxIterations);
            result.status = passes::SsrStatus::Miss;
            for (int i = 0; i < limit; ++i) {
                const glm::vec3 sample = start + step * float(i);
                const float depthHere = grid.depthAt(glm::vec2(sample));
                const float thickness = sample.z - depthHere;
                if (depthHere < 1.0f && thickness >= 0.0f && thickness < settings.maxThickness) {
                    result.status = passes::SsrStatus::Hit;
                    result.uv = glm::vec2(sample);
                    break;
                }
            }
        }
    return out;
}

HitComparison compareHits(const std::vector<ReferenceHit>& reference, const gpu::HostImage& gpuHits,
                          float pixels) {
    HitComparison c;
    const glm::vec2 size(float(gpuHits.width), float(gpuHits.height));
    for (uint32_t y = 0; y < gpuHits.height; ++y)
        for (uint32_t x = 0; x < gpuHits.width; ++x) {
            const float* g = gpuHits.texel<float>(x, y);
            const ReferenceHit& r = reference[std::size_t(y) * gpuHits.width + x];
            const auto gpuStatus = static_cast<passes::SsrStatus>(int(g[2]));
            if (gpuStatus == passes::SsrStatus::NotReflective && r.status == passes::SsrStatus::NotReflective)
                continue;
            ++c.reflective;
            if (gpuStatus != r.status) {
                ++c.statusMismatch;
                continue;
            }
            if (gpuStatus == passes::SsrStatus::Hit) {
                const glm::vec2 delta = glm::abs((glm::vec2(g[0], g[1]) - r.uv) * size);
                if (delta.x > pixels || delta.y > pixels) {
                    ++c.positionMismatch;
                    continue;
                }
            }
            ++c.agreeing;
        }
    return c;
}

} // namespace glint::testing
