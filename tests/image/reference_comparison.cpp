#include "reference_comparison.h"

#include "glossy_renderer.h"
#include "io/image_convert.h"
#include "reference_output.h"
#include "shading_model.h"
#include "ssr/ssr_pass.h"

#include <algorithm>
#include <cmath>

namespace glint::testing {
namespace {

glm::vec4 texel(const gpu::HostImage& image, uint32_t x, uint32_t y) {
    float v[4];
    io::texelAsFloat4(image, x, y, v);
    return {v[0], v[1], v[2], v[3]};
}

glm::vec3 worldAt(const gpu::HostImage& depth, const scene::FrameUniforms& u, uint32_t x, uint32_t y) {
    const float d = *depth.texel<float>(x, y);
    const glm::vec2 ndc =
        (glm::vec2(float(x), float(y)) + 0.5f) / glm::vec2(depth.width, depth.height) * 2.0f - 1.0f;
    const glm::vec4 w = u.inverseViewProjection * glm::vec4(ndc, d, 1.0f);
    return glm::vec3(w) / w.w;
}

std::optional<ComparisonGroup> groupOf(reference::ReflectionTruth t) {
    switch (t) {
    case reference::ReflectionTruth::Visible:
        return ComparisonGroup::Visible;
    case reference::ReflectionTruth::Sky:
        return ComparisonGroup::Sky;
    case reference::ReflectionTruth::OffScreen:
        return ComparisonGroup::OffScreen;
    case reference::ReflectionTruth::Occluded:
        return ComparisonGroup::Occluded;
    case reference::ReflectionTruth::Background:
        break;
    }
    return std::nullopt;
}

glm::u8vec3 heat(float t) { // black -> red -> yellow -> white
    t = std::clamp(t, 0.0f, 1.0f) * 3.0f;
    const glm::vec3 c = t < 1.0f   ? glm::vec3(t, 0, 0)
                        : t < 2.0f ? glm::vec3(1, t - 1.0f, 0)
                                   : glm::vec3(1, 1, t - 2.0f);
    return glm::u8vec3(glm::round(c * 255.0f));
}

} // namespace

RenderOptions referenceCaptureOptions(uint32_t width, uint32_t height,
                                      std::optional<passes::SsrSettings> ssr) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.capture = true;
    o.ssr = ssr;
    return o;
}

reference::ReferenceFrame traceReference(const scene::Scene& s, uint32_t width, uint32_t height,
                                         reference::ReflectionModel model, uint32_t samples,
                                         const reference::EnvironmentLighting* environment) {
    const reference::RayScene rays(s);
    reference::ReferenceSettings settings;
    settings.model = model;
    settings.samples = samples;
    settings.environment = environment;
    return reference::renderReference(rays, scene::makeFrameUniforms(s, width, height), settings);
}

RenderResult renderCase(gpu::Context& context, const scene::Scene& s, uint32_t width, uint32_t height,
                        const ReflectionCase& c, passes::SsrTracer tracer) {
    passes::SsrSettings settings = c.ssr;
    settings.tracer = tracer;
    if (settings.glossy.enabled)
        return renderGlossyCapture(context, s, width, height, settings, c.frames);
    return renderScene(context, s, referenceCaptureOptions(width, height, settings));
}

const char* groupName(ComparisonGroup g) {
    switch (g) {
    case ComparisonGroup::Visible:
        return "visible";
    case ComparisonGroup::VisibleHit:
        return "visible, SSR hit";
    case ComparisonGroup::VisibleMissed:
        return "visible, SSR missed";
    case ComparisonGroup::Sky:
        return "sky";
    case ComparisonGroup::OffScreen:
        return "off-screen";
    case ComparisonGroup::Occluded:
        return "occluded";
    case ComparisonGroup::CanKnow:
        return "SSR can know (visible + sky)";
    case ComparisonGroup::CannotKnow:
        return "SSR cannot know (off-screen + occluded)";
    case ComparisonGroup::Count:
        break;
    }
    return "?";
}

ReferenceComparison compareWithReference(const RenderResult& ssr, const reference::ReferenceFrame& frame,
                                         const reference::EnvironmentLighting* map) {
    const uint32_t w = frame.width, h = frame.height;
    const scene::FrameUniforms& u = ssr.uniforms;
    const auto lighting = reference::Lighting::fromUniforms(u, map);
    const glm::vec3 camera(u.cameraPosition);
    const float pixelAngle = 2.0f / (std::abs(u.projection[1][1]) * float(h)); // at distance 1
    ReferenceComparison c;
    c.ssrTerm = frame.reflection;
    std::vector<std::optional<ComparisonGroup>> group(frame.truth.size());
    std::vector<uint8_t> hit(frame.truth.size(), 0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const std::size_t i = frame.index(x, y);
            const glm::vec4 status = texel(ssr.hits, x, y);
            if (status.z == float(passes::SsrStatus::NotReflective))
                continue; // SSR leaves the pixel alone: nothing of it to compare
            const glm::vec3 p = worldAt(ssr.depth, u, x, y);
            const float tolerance = 3.0f * pixelAngle * glm::length(p - camera) + 1e-3f;
            const auto g = groupOf(frame.truth[i]);
            if (!g || glm::length(frame.position[i] - p) > tolerance) {
                ++c.mismatched;
                continue;
            }
            // The composite's replacement: the environment's term plus confidence x the difference.
            const glm::vec4 reflection = texel(ssr.ssrReflection, x, y);
            const glm::vec4 normalMask = texel(ssr.normalMask, x, y);
            const float roughness = reference::shadingRoughness(texel(ssr.specular, x, y).a);
            const glm::vec3 v = glm::normalize(camera - p);
            const glm::vec3 environment = reference::environmentSpecular(
                lighting, glm::reflect(-v, glm::normalize(glm::vec3(normalMask))), roughness);
            c.ssrTerm.pixels[i] = environment + reflection.a * (glm::vec3(reflection) - environment);
            group[i] = g;
            hit[i] = status.z == float(passes::SsrStatus::Hit);
        }
    // The perfect screen-space tracer: full confidence in the main view's colour at the true point.
    io::FloatImage bestTerm = c.ssrTerm;
    for (std::size_t i = 0; i < group.size(); ++i)
        if (group[i] == ComparisonGroup::Visible) {
            const glm::vec2 q = frame.truePixel[i];
            bestTerm.pixels[i] = glm::vec3(
                texel(ssr.sceneColor, std::min(uint32_t(q.x), w - 1), std::min(uint32_t(q.y), h - 1)));
        }
    const io::FloatImage reference = reference::displayValues(frame.reflection);
    const io::FloatImage test = reference::displayValues(c.ssrTerm);
    const io::FloatImage best = reference::displayValues(bestTerm);
    c.flip = io::computeFlip(reference, test);
    const io::FlipMap bestFlip = io::computeFlip(reference, best);
    constexpr std::size_t kGroups = std::size_t(ComparisonGroup::Count);
    double errorSum[kGroups] = {}, flipSum[kGroups] = {}, bestErrorSum[kGroups] = {},
           bestFlipSum[kGroups] = {};
    auto maxChannel = [](glm::vec3 a, glm::vec3 b) {
        const glm::vec3 d = glm::abs(a - b) * 255.0f;
        return double(std::max(d.x, std::max(d.y, d.z)));
    };
    for (std::size_t i = 0; i < group.size(); ++i) {
        if (!group[i])
            continue;
        const double error = maxChannel(test.pixels[i], reference.pixels[i]);
        const double bestError = maxChannel(best.pixels[i], reference.pixels[i]);
        const bool canKnow = *group[i] == ComparisonGroup::Visible || *group[i] == ComparisonGroup::Sky;
        std::vector<ComparisonGroup> groups{*group[i],
                                            canKnow ? ComparisonGroup::CanKnow : ComparisonGroup::CannotKnow};
        if (*group[i] == ComparisonGroup::Visible)
            groups.push_back(hit[i] ? ComparisonGroup::VisibleHit : ComparisonGroup::VisibleMissed);
        for (ComparisonGroup g : groups) {
            GroupFigures& f = c.groups[std::size_t(g)];
            ++f.pixels;
            f.hits += hit[i];
            errorSum[std::size_t(g)] += error;
            flipSum[std::size_t(g)] += c.flip.error[i];
            bestErrorSum[std::size_t(g)] += bestError;
            bestFlipSum[std::size_t(g)] += bestFlip.error[i];
        }
    }
    for (std::size_t g = 0; g < kGroups; ++g)
        if (c.groups[g].pixels) {
            c.groups[g].meanError = errorSum[g] / double(c.groups[g].pixels);
            c.groups[g].flipMean = flipSum[g] / double(c.groups[g].pixels);
            c.groups[g].bestMeanError = bestErrorSum[g] / double(c.groups[g].pixels);
            c.groups[g].bestFlipMean = bestFlipSum[g] / double(c.groups[g].pixels);
        }
    // Pixels outside the compared set carry the reference on both sides; FLIP's filters
    // still spread the compared pixels' differences a little into them, so the maps show
    // only compared pixels.
    for (std::size_t i = 0; i < group.size(); ++i)
        if (!group[i])
            c.flip.error[i] = -1.0f;
    return c;
}

io::Rgba8Image comparisonHeatMap(const ReferenceComparison& c, const reference::ReferenceFrame& frame) {
    io::Rgba8Image map{frame.width, frame.height, std::vector<uint8_t>(frame.truth.size() * 4, 255)};
    const io::FloatImage shaded = reference::displayValues(frame.shaded);
    for (std::size_t i = 0; i < frame.truth.size(); ++i) {
        const float e = c.flip.error[i];
        const float grey = glm::dot(shaded.pixels[i], glm::vec3(0.3f, 0.59f, 0.11f)) * 0.35f;
        const glm::u8vec3 colour = e >= 0.0f ? heat(e) : glm::u8vec3(uint8_t(grey * 255.0f));
        for (int k = 0; k < 3; ++k)
            map.pixels[4 * i + k] = colour[k];
    }
    return io::sideBySide(map, reference::truthImage(frame));
}

} // namespace glint::testing
