#include "environment_lighting.h"

#include "core/error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/gtc/packing.hpp>
#include <thread>

namespace glint::reference {
namespace {

constexpr float kPi = 3.14159265359f;
constexpr float kHalfMax = 65504.0f;

// The device stores every map as float16; rounding the same way keeps the two equal.
glm::vec3 asHalf(glm::vec3 v) {
    glm::vec3 out;
    for (int c = 0; c < 3; ++c)
        out[c] = glm::unpackHalf1x16(glm::packHalf1x16(std::clamp(v[c], 0.0f, kHalfMax)));
    return out;
}

// The sampler: linear, u repeats, v clamps to the edge.
glm::vec3 bilinear(const EnvironmentImage& image, glm::vec2 uv) {
    const float x = uv.x * float(image.width) - 0.5f, y = uv.y * float(image.height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float tx = x - fx, ty = y - fy;
    const int w = int(image.width), h = int(image.height);
    auto fetch = [&](int px, int py) {
        px = ((px % w) + w) % w;
        py = std::clamp(py, 0, h - 1);
        return image.at(px, py);
    };
    const int x0 = int(fx), y0 = int(fy);
    return glm::mix(glm::mix(fetch(x0, y0), fetch(x0 + 1, y0), tx),
                    glm::mix(fetch(x0, y0 + 1), fetch(x0 + 1, y0 + 1), tx), ty);
}

glm::vec3 trilinear(const std::vector<EnvironmentImage>& mips, glm::vec2 uv, float lod) {
    lod = std::clamp(lod, 0.0f, float(mips.size() - 1));
    const auto low = std::size_t(std::floor(lod));
    const std::size_t high = std::min(low + 1, mips.size() - 1);
    return glm::mix(bilinear(mips[low], uv), bilinear(mips[high], uv), lod - float(low));
}

// environment_downsample.comp: the average of the source texels under each destination texel.
EnvironmentImage downsample(const EnvironmentImage& src) {
    EnvironmentImage dst{std::max(1u, src.width / 2), std::max(1u, src.height / 2), {}};
    dst.texels.resize(std::size_t(dst.width) * dst.height);
    for (uint32_t y = 0; y < dst.height; ++y)
        for (uint32_t x = 0; x < dst.width; ++x) {
            const uint32_t bx = x * src.width / dst.width, by = y * src.height / dst.height;
            const uint32_t ex = std::max(((x + 1) * src.width + dst.width - 1) / dst.width, bx + 1);
            const uint32_t ey = std::max(((y + 1) * src.height + dst.height - 1) / dst.height, by + 1);
            glm::vec3 sum(0.0f);
            for (uint32_t sy = by; sy < ey; ++sy)
                for (uint32_t sx = bx; sx < ex; ++sx)
                    sum += src.at(int(sx), int(sy));
            dst.texels[std::size_t(y) * dst.width + x] = asHalf(sum / float((ex - bx) * (ey - by)));
        }
    return dst;
}

glm::vec2 hammersley(uint32_t i, uint32_t count) {
    uint32_t bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {float(i) / float(count), float(bits) * 2.3283064365386963e-10f};
}

glm::mat3 basisAround(glm::vec3 n) {
    const glm::vec3 up = std::abs(n.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t = glm::normalize(glm::cross(up, n));
    return {t, glm::cross(n, t), n};
}

// environment_prefilter.comp, both modes.
class Prefilter {
public:
    explicit Prefilter(const std::vector<EnvironmentImage>& radiance) : radiance_(radiance) {}

    glm::vec3 specular(glm::vec3 n, float roughness, uint32_t destinationWidth) const {
        if (roughness <= 0.0f) {
            const float lod = std::log2(float(radiance_[0].width) / float(destinationWidth));
            return trilinear(radiance_, equirectUv(n), std::max(lod, 0.0f));
        }
        const float alpha = roughness * roughness, a2 = alpha * alpha;
        const glm::mat3 basis = basisAround(n);
        const uint32_t count = kSpecularSamples;
        glm::vec3 sum(0.0f);
        float weight = 0.0f;
        for (uint32_t i = 0; i < count; ++i) {
            const glm::vec2 xi = hammersley(i, count);
            const float phi = 2.0f * kPi * xi.x;
            const float cosTheta = std::sqrt((1.0f - xi.y) / (1.0f + (a2 - 1.0f) * xi.y));
            const float sinTheta = std::sqrt(1.0f - cosTheta * cosTheta);
            const glm::vec3 h =
                basis * glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            const glm::vec3 l = 2.0f * glm::dot(n, h) * h - n;
            const float nDotL = glm::dot(n, l);
            if (nDotL <= 0.0f)
                continue;
            const float d = cosTheta * cosTheta * (a2 - 1.0f) + 1.0f;
            const float pdf = a2 / (kPi * d * d) / 4.0f;
            sum += radianceAt(l, 1.0f / (float(count) * pdf)) * nDotL;
            weight += nDotL;
        }
        return sum / std::max(weight, 1e-6f);
    }

    glm::vec3 irradiance(glm::vec3 n) const {
        const glm::mat3 basis = basisAround(n);
        const uint32_t count = kIrradianceSamples;
        glm::vec3 sum(0.0f);
        for (uint32_t i = 0; i < count; ++i) {
            const glm::vec2 xi = hammersley(i, count);
            const float phi = 2.0f * kPi * xi.x;
            const float cosTheta = std::sqrt(1.0f - xi.y), sinTheta = std::sqrt(xi.y);
            const glm::vec3 l =
                basis * glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            const float pdf = std::max(cosTheta, 1e-4f) / kPi;
            sum += radianceAt(l, 1.0f / (float(count) * pdf));
        }
        return sum / float(count);
    }

private:
    glm::vec3 radianceAt(glm::vec3 d, float sampleSolidAngle) const {
        const float sinTheta = std::sqrt(std::max(1.0f - d.y * d.y, 1e-6f));
        const float texel =
            2.0f * kPi * kPi / (float(radiance_[0].width) * float(radiance_[0].height)) * sinTheta;
        const float lod = std::max(0.5f * std::log2(sampleSolidAngle / texel) + 1.0f, 0.0f);
        return trilinear(radiance_, equirectUv(d), lod);
    }
    const std::vector<EnvironmentImage>& radiance_;
};

// Fills every texel of `image` with f(direction of its centre), rows spread over threads.
template <typename F> void fill(EnvironmentImage& image, uint32_t threads, const F& f) {
    image.texels.assign(std::size_t(image.width) * image.height, glm::vec3(0.0f));
    std::atomic<uint32_t> nextRow{0};
    auto work = [&] {
        for (uint32_t y = nextRow++; y < image.height; y = nextRow++)
            for (uint32_t x = 0; x < image.width; ++x)
                image.texels[std::size_t(y) * image.width + x] =
                    asHalf(f(equirectDirection((glm::vec2(float(x), float(y)) + 0.5f) /
                                               glm::vec2(float(image.width), float(image.height)))));
    };
    std::vector<std::thread> pool;
    for (uint32_t t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
}

} // namespace

glm::vec2 equirectUv(glm::vec3 direction) {
    const glm::vec3 d = glm::normalize(direction);
    return {std::atan2(d.x, -d.z) / (2.0f * kPi) + 0.5f, std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 equirectDirection(glm::vec2 uv) {
    const float phi = (uv.x - 0.5f) * 2.0f * kPi, theta = uv.y * kPi;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

EnvironmentLighting::EnvironmentLighting(const io::HdrImage& image, const std::string& name,
                                         uint32_t threads) {
    if (image.width == 0 || image.height == 0 ||
        image.rgb.size() != std::size_t(image.width) * image.height * 3)
        throw Error("environment '" + name + "': " + std::to_string(image.rgb.size()) + " values for " +
                    std::to_string(image.width) + "x" + std::to_string(image.height) + " pixels");
    threads = std::max(1u, threads ? threads : std::thread::hardware_concurrency());
    EnvironmentImage top{image.width, image.height, {}};
    top.texels.resize(std::size_t(image.width) * image.height);
    for (std::size_t i = 0; i < top.texels.size(); ++i)
        top.texels[i] = asHalf({image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]});
    radiance_.push_back(std::move(top));
    while (radiance_.back().width > 1 || radiance_.back().height > 1)
        radiance_.push_back(downsample(radiance_.back()));
    const Prefilter prefilter(radiance_);
    const uint32_t width = std::clamp(image.width, kSpecularMinWidth, kSpecularMaxWidth);
    for (uint32_t mip = 0; mip < kSpecularLevels; ++mip) {
        EnvironmentImage level{std::max(1u, width >> mip), std::max(1u, (width / 2) >> mip), {}};
        const float roughness = float(mip) / float(kSpecularLevels - 1);
        fill(level, threads, [&](glm::vec3 n) { return prefilter.specular(n, roughness, level.width); });
        specular_.push_back(std::move(level));
    }
    irradiance_ = {kIrradianceWidth, kIrradianceWidth / 2, {}};
    fill(irradiance_, threads, [&](glm::vec3 n) { return prefilter.irradiance(n); });
}

EnvironmentLighting EnvironmentLighting::load(const std::string& path, uint32_t threads) {
    return EnvironmentLighting(io::readHdr(path), path, threads);
}

glm::vec3 EnvironmentLighting::radiance(glm::vec3 direction) const {
    return bilinear(radiance_[0], equirectUv(direction));
}

glm::vec3 EnvironmentLighting::specular(glm::vec3 direction, float roughness) const {
    return trilinear(specular_, equirectUv(direction),
                     std::clamp(roughness, 0.0f, 1.0f) * float(specular_.size() - 1));
}

glm::vec3 EnvironmentLighting::irradiance(glm::vec3 normal) const {
    return bilinear(irradiance_, equirectUv(normal));
}

} // namespace glint::reference
