#include "ssr_ground_truth.h"

#include "io/image_convert.h"
#include "ssr/ssr_pass.h"

#include <algorithm>
#include <cmath>

namespace glint::testing {
namespace {

constexpr glm::mat4 kMirror{{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}; // y -> -y

glm::vec3 rgbAt(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return {v[0], v[1], v[2]};
}

glm::vec3 normalAt(const gpu::HostImage& normalMask, uint32_t x, uint32_t y) {
    return glm::normalize(rgbAt(normalMask, x, y));
}

// World position of pixel (x, y) from its depth.
glm::vec3 worldAt(const gpu::HostImage& depth, const scene::FrameUniforms& u, uint32_t x, uint32_t y) {
    const float d = *depth.texel<float>(x, y);
    const glm::vec2 ndc =
        (glm::vec2(float(x), float(y)) + 0.5f) / glm::vec2(depth.width, depth.height) * 2.0f - 1.0f;
    const glm::vec4 w = u.inverseViewProjection * glm::vec4(ndc, d, 1.0f);
    return glm::vec3(w) / w.w;
}

bool isFloor(const gpu::HostImage& depth, const gpu::HostImage& normalMask, const scene::FrameUniforms& u,
             uint32_t x, uint32_t y) {
    if (*depth.texel<float>(x, y) >= 1.0f)
        return false;
    const glm::vec3 p = worldAt(depth, u, x, y);
    return std::abs(p.y) < 1e-3f * std::max(1.0f, glm::length(p - glm::vec3(u.cameraPosition))) &&
           normalAt(normalMask, x, y).y > 0.999f;
}

float srgbEncode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float maxChannelError(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(displayValue(a) - displayValue(b));
    return std::max(d.x, std::max(d.y, d.z));
}

} // namespace

glm::vec3 displayValue(glm::vec3 x) {
    const glm::vec3 t = glm::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
    return glm::vec3(srgbEncode(t.x), srgbEncode(t.y), srgbEncode(t.z)) * 255.0f;
}

scene::Scene withoutFloor(const scene::Scene& scene) {
    scene::Scene s = scene;
    s.instances.clear();
    for (const scene::Instance& inst : scene.instances) {
        const uint32_t material = scene.meshes[inst.mesh].material;
        if (scene.materials[material].name != "floor")
            s.instances.push_back(inst);
    }
    return s;
}

// lookAt(M c, M t, M up) is the mirrored view with x flipped back (a proper camera, so
// triangle winding and gl_FrontFacing stay right): main pixel (x, y) reflects into
// mirror pixel (width - 1 - x, y).
scene::Camera mirroredInFloor(const scene::Camera& camera) {
    scene::Camera m = camera;
    m.position = glm::vec3(kMirror * glm::vec4(camera.position, 1.0f));
    m.target = glm::vec3(kMirror * glm::vec4(camera.target, 1.0f));
    m.up = glm::vec3(kMirror * glm::vec4(camera.up, 0.0f));
    return m;
}

MirrorTruth buildMirrorTruth(gpu::Context& context, const scene::Scene& scene, const RenderResult& main,
                             const RenderOptions& options) {
    scene::Scene mirrorScene = withoutFloor(scene);
    mirrorScene.camera = mirroredInFloor(scene.camera);
    RenderOptions mirrorOptions = options;
    mirrorOptions.ssr.reset();
    mirrorOptions.capture = true;
    const RenderResult mirror = renderScene(context, mirrorScene, mirrorOptions);

    const uint32_t w = main.depth.width, h = main.depth.height;
    const scene::FrameUniforms& u = main.uniforms;
    const glm::vec3 camera(u.cameraPosition);
    // A pixel's footprint at distance 1: tolerances scale with it.
    const float pixelAngle = 2.0f * std::tan(scene.camera.verticalFov * 0.5f) / float(h);
    MirrorTruth truth;
    truth.width = w;
    truth.height = h;
    truth.pixels.resize(std::size_t(w) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            if (!isFloor(main.depth, main.normalMask, u, x, y))
                continue;
            TruthPixel& t = truth.pixels[std::size_t(y) * w + x];
            const uint32_t mx = w - 1 - x;
            t.mirrorColor = rgbAt(mirror.sceneColor, mx, y);
            if (*mirror.depth.texel<float>(mx, y) >= 1.0f) {
                t.kind = TruthKind::Sky;
                continue;
            }
            const glm::vec3 q = worldAt(mirror.depth, mirror.uniforms, mx, y);
            const glm::vec4 clip = u.viewProjection * glm::vec4(q, 1.0f);
            const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(w, h);
            if (clip.w <= 0.0f || pixel.x < 0.0f || pixel.y < 0.0f || pixel.x >= float(w) ||
                pixel.y >= float(h)) {
                t.kind = TruthKind::OffScreen;
                continue;
            }
            t.truePixel = pixel;
            const uint32_t qx = std::min(uint32_t(pixel.x), w - 1), qy = std::min(uint32_t(pixel.y), h - 1);
            // Same surface in both views: positions within a few pixel footprints (the
            // true point lies anywhere inside its pixel, on a surface that may slope),
            // and the same side of it facing both cameras.
            const float tolerance = 3.0f * pixelAngle * glm::length(q - camera) + 1e-3f;
            const bool samePoint = *main.depth.texel<float>(qx, qy) < 1.0f &&
                                   glm::length(worldAt(main.depth, u, qx, qy) - q) <= tolerance;
            const bool sameSide =
                glm::dot(normalAt(main.normalMask, qx, qy), normalAt(mirror.normalMask, mx, y)) > 0.8f;
            t.kind = samePoint && sameSide ? TruthKind::Visible : TruthKind::Occluded;
            t.sceneColorAtTruth = rgbAt(main.sceneColor, qx, qy);
        }
    return truth;
}

QualityMetrics measureQuality(const MirrorTruth& truth, const gpu::HostImage& hits,
                              const gpu::HostImage& reflection, float withinPixels) {
    QualityMetrics m;
    double colorError = 0.0, bestError = 0.0;
    std::size_t colorWithin = 0, bestWithin = 0;
    const glm::vec2 size(float(truth.width), float(truth.height));
    for (uint32_t y = 0; y < truth.height; ++y)
        for (uint32_t x = 0; x < truth.width; ++x) {
            const TruthPixel& t = truth.at(x, y);
            if (t.kind == TruthKind::NotFloor)
                continue;
            ++m.floor;
            const float* h = hits.texel<float>(x, y);
            const bool hit = h[2] == float(passes::SsrStatus::Hit);
            switch (t.kind) {
            case TruthKind::Visible: {
                ++m.visible;
                const bool within =
                    hit && glm::length(glm::vec2(h[0], h[1]) * size - t.truePixel) <= withinPixels;
                m.hitsWithin += within;
                m.hitsWrong += hit && !within;
                m.visibleMissed += !hit;
                if (!reflection.bytes.empty()) {
                    const float e = maxChannelError(rgbAt(reflection, x, y), t.mirrorColor);
                    colorError += e;
                    colorWithin += e <= 8.0f;
                }
                const float best = maxChannelError(t.sceneColorAtTruth, t.mirrorColor);
                bestError += best;
                bestWithin += best <= 8.0f;
                break;
            }
            case TruthKind::Sky:
            case TruthKind::OffScreen:
                ++m.skyOrOffScreen;
                m.falseHits += hit;
                break;
            case TruthKind::Occluded:
                ++m.occluded;
                m.occludedHits += hit;
                break;
            case TruthKind::NotFloor:
                break;
            }
        }
    if (m.visible) {
        const double n = double(m.visible);
        m.meanColorError = colorError / n;
        m.colorWithin8 = double(colorWithin) / n;
        m.bestMeanColorError = bestError / n;
        m.bestColorWithin8 = double(bestWithin) / n;
    }
    return m;
}

io::Rgba8Image qualityErrorImage(const MirrorTruth& truth, const gpu::HostImage& hits,
                                 const io::Rgba8Image& shown, float withinPixels) {
    io::Rgba8Image out = shown;
    const glm::vec2 size(float(truth.width), float(truth.height));
    for (uint32_t y = 0; y < truth.height; ++y)
        for (uint32_t x = 0; x < truth.width; ++x) {
            uint8_t* p = out.at(x, y);
            const TruthPixel& t = truth.at(x, y);
            const float* h = hits.texel<float>(x, y);
            const bool hit = h[2] == float(passes::SsrStatus::Hit);
            glm::u8vec3 c(0);
            switch (t.kind) {
            case TruthKind::NotFloor:
                c = glm::u8vec3(p[0] / 3, p[1] / 3, p[2] / 3);
                break;
            case TruthKind::Visible:
                c = !hit ? glm::u8vec3(40, 90, 255)
                    : glm::length(glm::vec2(h[0], h[1]) * size - t.truePixel) <= withinPixels
                        ? glm::u8vec3(40, 200, 60)
                        : glm::u8vec3(255, 150, 0);
                break;
            case TruthKind::Sky:
            case TruthKind::OffScreen:
                c = hit ? glm::u8vec3(255, 20, 20) : glm::u8vec3(110, 110, 110);
                break;
            case TruthKind::Occluded:
                c = hit ? glm::u8vec3(150, 60, 170) : glm::u8vec3(0, 0, 0);
                break;
            }
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = 255;
        }
    return out;
}

std::vector<std::string> qualityFailures(const QualityMetrics& m) {
    std::vector<std::string> failures;
    auto percent = [](double v) { return std::to_string(v * 100.0) + " %"; };
    if (m.visible < 1000)
        failures.push_back("too few floor pixels with a visible true reflection: " +
                           std::to_string(m.visible));
    if (m.hitShare() < kMinHitShare)
        failures.push_back("hits within 1.5 px of the true point: " + percent(m.hitShare()));
    if (m.falseHitShare() > kMaxFalseHitShare)
        failures.push_back("false hits on sky/off-screen truth: " + percent(m.falseHitShare()));
    return failures;
}

} // namespace glint::testing
