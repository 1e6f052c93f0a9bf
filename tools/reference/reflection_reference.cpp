#include "reflection_reference.h"

#include "ggx_sampling.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace glint::reference {
namespace {

constexpr float kFar = 1e30f;

// Rays leave a surface from just above it, so they do not hit it again.
float offsetFor(glm::vec3 p) {
    return 1e-4f * std::max(1.0f, glm::length(p));
}

struct PixelResult {
    glm::vec3 reflection{0.0f}, specularWeight{0.0f}, shaded{0.0f}, position{0.0f};
    float roughness = 0.0f;
    bool reflective = false;
    ReflectionTruth truth = ReflectionTruth::Background;
    glm::vec2 truePixel{0.0f};
};

class PixelTracer {
public:
    PixelTracer(const RayScene& scene, const scene::FrameUniforms& u, const ReferenceSettings& settings)
        : scene_(scene), u_(u), settings_(settings),
          lighting_(Lighting::fromUniforms(u, settings.environment)), camera_(u.cameraPosition) {}

    PixelResult trace(uint32_t x, uint32_t y) const {
        PixelResult out;
        const glm::vec3 direction = viewDirection(x, y); // viewDirectionAt() of environment.glsl
        const RayHit primary = scene_.intersect(camera_, direction, 0.0f, kFar);
        if (!primary.hit) {
            out.shaded = environmentRadiance(lighting_, direction);
            return out;
        }
        const SurfacePoint& s = primary.surface;
        out.position = s.position;
        out.roughness = s.roughness;
        out.reflective = primary.reflective;
        const ShadedPoint shaded = shadeSurface(s, camera_, lighting_);
        out.specularWeight = shaded.specularWeight;
        const glm::vec3 v = -direction;
        const glm::vec3 origin = s.position + primary.geometricNormal * offsetFor(s.position);
        const glm::vec3 mirror = glm::reflect(direction, s.normal);
        const RayHit mirrorHit = scene_.intersect(origin, mirror, 0.0f, kFar);
        out.truth = classify(mirrorHit, out.truePixel);
        if (settings_.model == ReflectionModel::Mirror) {
            out.reflection = radiance(origin, mirror, mirrorHit);
        } else {
            const float alpha = shadingRoughness(s.roughness) * shadingRoughness(s.roughness);
            const glm::vec2 rotation = pixelRotation(x, y);
            glm::vec3 sum(0.0f);
            float weights = 0.0f;
            for (uint32_t i = 0; i < settings_.samples; ++i) {
                const glm::vec3 h =
                    sampleVisibleNormal(s.normal, v, alpha, hammersley(i, settings_.samples, rotation));
                const glm::vec3 l = glm::reflect(-v, h);
                // Directions into the surface carry no light (weight 0, still a sample).
                const float weight = smithG1(glm::dot(s.normal, l), alpha);
                if (weight <= 0.0f || glm::dot(primary.geometricNormal, l) <= 0.0f)
                    continue;
                sum += weight * radiance(origin, l, scene_.intersect(origin, l, 0.0f, kFar));
                weights += weight;
            }
            out.reflection = weights > 0.0f ? sum / weights : glm::vec3(0.0f);
        }
        out.shaded = shaded.withoutSpecularIbl + out.specularWeight * out.reflection;
        return out;
    }

private:
    glm::vec3 viewDirection(uint32_t x, uint32_t y) const {
        const glm::vec2 ndc =
            (glm::vec2(float(x), float(y)) + 0.5f) * glm::vec2(u_.viewport.z, u_.viewport.w) * 2.0f - 1.0f;
        const glm::vec4 far = u_.inverseViewProjection * glm::vec4(ndc, 1.0f, 1.0f);
        return glm::normalize(glm::vec3(far) / far.w - camera_);
    }

    // The light arriving along a ray: the hit surface shaded toward the ray's origin
    // (its own specular is the environment's, as in every raster view), or the sky.
    glm::vec3 radiance(glm::vec3 origin, glm::vec3 direction, const RayHit& hit) const {
        if (!hit.hit)
            return environmentRadiance(lighting_, direction);
        return shadeSurface(hit.surface, origin, lighting_).color;
    }

    ReflectionTruth classify(const RayHit& hit, glm::vec2& truePixel) const {
        if (!hit.hit)
            return ReflectionTruth::Sky;
        const glm::vec3 q = hit.surface.position;
        const glm::vec4 clip = u_.viewProjection * glm::vec4(q, 1.0f);
        if (clip.w <= 0.0f || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w || clip.z < 0.0f ||
            clip.z > clip.w)
            return ReflectionTruth::OffScreen;
        // Visible means the main view shows q in its pixels: the camera ray through the
        // pixel q projects into hits the same surface there (within a few pixel
        // footprints, same side facing), as a screen-space tracer needs it. Points hidden
        // behind others, seen from their other side, or thinner than a pixel (a roof's
        // underside at a grazing angle, a contact edge) are occluded.
        const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(u_.viewport);
        truePixel = pixel;
        const uint32_t px = std::min(uint32_t(pixel.x), uint32_t(u_.viewport.x) - 1);
        const uint32_t py = std::min(uint32_t(pixel.y), uint32_t(u_.viewport.y) - 1);
        const glm::vec3 direction = viewDirection(px, py);
        const RayHit seen = scene_.intersect(camera_, direction, 0.0f, kFar);
        const float footprint =
            2.0f / (std::abs(u_.projection[1][1]) * u_.viewport.y); // a pixel at distance 1
        const float tolerance = 3.0f * footprint * glm::length(q - camera_) + 1e-3f;
        if (!seen.hit || glm::length(seen.surface.position - q) > tolerance ||
            glm::dot(seen.surface.normal, hit.surface.normal) <= 0.8f)
            return ReflectionTruth::Occluded;
        return ReflectionTruth::Visible;
    }

    const RayScene& scene_;
    const scene::FrameUniforms& u_;
    const ReferenceSettings& settings_;
    Lighting lighting_;
    glm::vec3 camera_;
};

} // namespace

const char* truthName(ReflectionTruth t) {
    switch (t) {
    case ReflectionTruth::Background:
        return "background";
    case ReflectionTruth::Visible:
        return "visible";
    case ReflectionTruth::Sky:
        return "sky";
    case ReflectionTruth::OffScreen:
        return "off-screen";
    case ReflectionTruth::Occluded:
        return "occluded";
    }
    return "?";
}

ReferenceFrame renderReference(const RayScene& scene, const scene::FrameUniforms& u,
                               const ReferenceSettings& settings) {
    ReferenceFrame f;
    f.width = uint32_t(u.viewport.x);
    f.height = uint32_t(u.viewport.y);
    f.reflection = f.specularWeight = f.shaded = io::FloatImage(f.width, f.height);
    const std::size_t n = std::size_t(f.width) * f.height;
    f.truth.assign(n, ReflectionTruth::Background);
    f.position.assign(n, glm::vec3(0.0f));
    f.truePixel.assign(n, glm::vec2(0.0f));
    f.roughness.assign(n, 0.0f);
    f.reflective.assign(n, 0);
    const PixelTracer tracer(scene, u, settings);
    std::atomic<uint32_t> nextRow{0};
    auto work = [&] {
        for (uint32_t y = nextRow++; y < f.height; y = nextRow++)
            for (uint32_t x = 0; x < f.width; ++x) {
                const PixelResult r = tracer.trace(x, y);
                const std::size_t i = f.index(x, y);
                f.reflection.pixels[i] = r.reflection;
                f.specularWeight.pixels[i] = r.specularWeight;
                f.shaded.pixels[i] = r.shaded;
                f.truth[i] = r.truth;
                f.truePixel[i] = r.truePixel;
                f.position[i] = r.position;
                f.roughness[i] = r.roughness;
                f.reflective[i] = r.reflective;
            }
    };
    const uint32_t threads =
        std::max(1u, settings.threads ? settings.threads : std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (uint32_t t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    return f;
}

} // namespace glint::reference
