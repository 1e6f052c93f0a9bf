#include "hiz_reference.h"

#include "io/image_convert.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::testing {

FloatImage fromHost(const gpu::HostImage& image) {
    FloatImage f{image.width, image.height, std::vector<float>(std::size_t(image.width) * image.height)};
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            f.texels[std::size_t(y) * image.width + x] = *image.texel<float>(x, y);
    return f;
}

std::vector<FloatImage> buildPyramid(const FloatImage& depth) {
    std::vector<FloatImage> levels{depth};
    while (levels.back().width > 1 || levels.back().height > 1) {
        const FloatImage& below = levels.back();
        FloatImage next{std::max(1u, below.width / 2), std::max(1u, below.height / 2), {}};
        next.texels.resize(std::size_t(next.width) * next.height);
        const uint32_t ex = 2 + (below.width & 1), ey = 2 + (below.height & 1);
        for (uint32_t y = 0; y < next.height; ++y)
            for (uint32_t x = 0; x < next.width; ++x) {
                float m = 1.0f;
                for (uint32_t j = 0; j < ey; ++j)
                    for (uint32_t i = 0; i < ex; ++i)
                        m = std::min(m, below.at(std::min(2 * x + i, below.width - 1),
                                                 std::min(2 * y + j, below.height - 1)));
                next.texels[std::size_t(y) * next.width + x] = m;
            }
        levels.push_back(std::move(next));
    }
    return levels;
}

std::vector<ReferenceHit> traceHiZReference(const std::vector<FloatImage>& pyramid,
                                            const gpu::HostImage& depth, const gpu::HostImage& normalMask,
                                            const scene::FrameUniforms& frame,
                                            const passes::SsrSettings& settings, int debugX, int debugY) {
    const uint32_t w = depth.width, h = depth.height;
    const glm::vec2 size{float(w), float(h)};
    const int maxLevel = int(pyramid.size()) - 1;
    std::vector<ReferenceHit> out(std::size_t(w) * h);
    auto cellCount = [&](int level) {
        return glm::vec2(float(pyramid[level].width), float(pyramid[level].height));
    };
    auto minDepth = [&](glm::vec2 cell, int level) {
        const FloatImage& l = pyramid[level];
        return l.at(uint32_t(std::clamp(int(cell.x), 0, int(l.width) - 1)),
                    uint32_t(std::clamp(int(cell.y), 0, int(l.height) - 1)));
    };
    for (uint32_t py = 0; py < h; ++py)
        for (uint32_t px = 0; px < w; ++px) {
            const bool debug = int(px) == debugX && int(py) == debugY;
            ReferenceHit& result = out[std::size_t(py) * w + px];
            const auto ray = referenceRay(depth, normalMask, frame, px, py);
            if (!ray)
                continue;
            const glm::vec3 p0 = ray->position, dir = ray->direction;
            const float dist = ray->maxDistance;
            result.status = passes::SsrStatus::NotTraced;
            const bool backward = dir.z < 0.0f;
            if (!(dir.z > 0.0f) && !(settings.traceTowardCamera && backward))
                continue;

            glm::vec2 crossStep(dir.x >= 0.0f ? 1.0f : -1.0f, dir.y >= 0.0f ? 1.0f : -1.0f);
            const glm::vec2 crossOffset = crossStep / size / 128.0f;
            crossStep = glm::clamp(crossStep, 0.0f, 1.0f);
            const glm::vec3 o = p0, d = dir * dist;
            const float minZ = o.z, maxZ = o.z + d.z, deltaZ = maxZ - minZ;
            const float rayDir = backward ? -1.0f : 1.0f;
            auto boundary = [&](glm::vec2 cell, glm::vec2 count, glm::vec2 offset) {
                const glm::vec2 b = (cell + crossStep) / count + offset;
                const glm::vec2 delta = (b - glm::vec2(o)) / glm::vec2(d);
                return o + d * std::min(delta.x, delta.y);
            };
            const int startLevel = std::min(settings.hizStartLevel, maxLevel);
            glm::vec3 p = boundary(glm::floor(glm::vec2(o) * cellCount(startLevel)), cellCount(startLevel),
                                   crossOffset * 64.0f);
            int level = startLevel, iteration = 0;
            while (level >= settings.hizStopLevel && p.z * rayDir <= maxZ * rayDir &&
                   iteration < settings.maxIterations) {
                const glm::vec2 count = cellCount(level);
                const glm::vec2 oldCell = glm::floor(glm::vec2(p) * count);
                const float cellMinZ = minDepth(oldCell, level);
                const glm::vec3 advanced =
                    (cellMinZ > p.z && !backward) ? o + d * ((cellMinZ - minZ) / deltaZ) : p;
                const glm::vec2 newCell = glm::floor(glm::vec2(advanced) * count);
                const float thickness = level == 0 ? p.z - cellMinZ : 0.0f;
                const bool crossed = (backward && cellMinZ > p.z) || thickness > settings.maxThickness ||
                                     cellMinZ >= 1.0f || oldCell != newCell;

                if (debug)
                    std::printf("it %d level %d p (%.5f %.5f %.6f) cell (%g %g) minZ %.6f adv (%.5f %.5f "
                                "%.6f) crossed %d\n",
                                iteration, level, p.x, p.y, p.z, oldCell.x, oldCell.y, cellMinZ, advanced.x,
                                advanced.y, advanced.z, int(crossed));
                p = crossed ? boundary(oldCell, count, crossOffset) : advanced;
                level = crossed ? std::min(maxLevel, level + 1) : level - 1;
                ++iteration;
            }
            result.status = level < settings.hizStopLevel ? passes::SsrStatus::Hit : passes::SsrStatus::Miss;
            if (result.status == passes::SsrStatus::Hit)
                result.uv = glm::vec2(p);
        }
    return out;
}

} // namespace glint::testing
