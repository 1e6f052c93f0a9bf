#include "io/flip.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace glint::io {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One channel of an image, row-major.
struct Plane {
    uint32_t width = 0, height = 0;
    std::vector<float> v;
    Plane(uint32_t w, uint32_t h) : width(w), height(h), v(std::size_t(w) * h, 0.0f) {}
    float& at(uint32_t x, uint32_t y) { return v[std::size_t(y) * width + x]; }
};

// Symmetric ("symm") boundary, as the paper's reference code convolves: -1 -> 0, n -> n - 1,
// for any offset (kernels may be wider than a small image).
uint32_t mirrored(int64_t i, uint32_t n) {
    const int64_t period = 2 * int64_t(n);
    int64_t m = i % period;
    if (m < 0)
        m += period;
    return uint32_t(m < n ? m : period - 1 - m);
}

// Convolution with the separable kernel kx(x) * ky(y) (odd lengths, centred).
Plane convolveSeparable(const Plane& in, const std::vector<float>& kx, const std::vector<float>& ky) {
    const int rx = int(kx.size() / 2), ry = int(ky.size() / 2);
    Plane rows(in.width, in.height), out(in.width, in.height);
    for (uint32_t y = 0; y < in.height; ++y)
        for (uint32_t x = 0; x < in.width; ++x) {
            float sum = 0.0f;
            for (int k = -rx; k <= rx; ++k)
                sum += kx[std::size_t(k + rx)] *
                       in.v[std::size_t(y) * in.width + mirrored(int64_t(x) - k, in.width)];
            rows.at(x, y) = sum;
        }
    for (uint32_t y = 0; y < in.height; ++y)
        for (uint32_t x = 0; x < in.width; ++x) {
            float sum = 0.0f;
            for (int k = -ry; k <= ry; ++k)
                sum += ky[std::size_t(k + ry)] *
                       rows.v[std::size_t(mirrored(int64_t(y) - k, in.height)) * in.width + x];
            out.at(x, y) = sum;
        }
    return out;
}

float srgbToLinear(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// sRGB primaries, D65.
glm::vec3 linearRgbToXyz(glm::vec3 c) {
    return {0.4124564f * c.r + 0.3575761f * c.g + 0.1804375f * c.b,
            0.2126729f * c.r + 0.7151522f * c.g + 0.0721750f * c.b,
            0.0193339f * c.r + 0.1191920f * c.g + 0.9503041f * c.b};
}
glm::vec3 xyzToLinearRgb(glm::vec3 c) {
    return {3.2404542f * c.x - 1.5371385f * c.y - 0.4985314f * c.z,
            -0.9692660f * c.x + 1.8760108f * c.y + 0.0415560f * c.z,
            0.0556434f * c.x - 0.2040259f * c.y + 1.0572252f * c.z};
}
const glm::vec3 kWhite = linearRgbToXyz(glm::vec3(1.0f));

glm::vec3 xyzToYcxcz(glm::vec3 c) {
    const glm::vec3 n = c / kWhite;
    return {116.0f * n.y - 16.0f, 500.0f * (n.x - n.y), 200.0f * (n.y - n.z)};
}
glm::vec3 ycxczToXyz(glm::vec3 c) {
    const float y = (c.x + 16.0f) / 116.0f;
    return glm::vec3(c.y / 500.0f + y, y, y - c.z / 200.0f) * kWhite;
}

// CIELAB with the Hunt adjustment (chroma scaled by 0.01 L: colours look less saturated
// when dark), the space in which FLIP's HyAB distance is taken.
glm::vec3 huntLab(glm::vec3 linearRgb) {
    const glm::vec3 n = linearRgbToXyz(linearRgb) / kWhite;
    constexpr float delta = 6.0f / 29.0f;
    auto f = [&](float t) {
        return t > delta * delta * delta ? std::cbrt(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
    };
    const float l = 116.0f * f(n.y) - 16.0f;
    const float a = 500.0f * (f(n.x) - f(n.y)), b = 200.0f * (f(n.y) - f(n.z));
    return {l, 0.01f * l * a, 0.01f * l * b};
}

float hyab(glm::vec3 p, glm::vec3 q) {
    return std::abs(p.x - q.x) + std::hypot(p.y - q.y, p.z - q.z);
}

// The contrast sensitivity filters, each a sum of two Gaussians in visual degrees
// (paper, section 4.1: achromatic, red-green and blue-yellow), normalized to sum 1.
struct Csf {
    float a1, b1, a2, b2;
};
constexpr Csf kCsf[3] = {
    {1.0f, 0.0047f, 0.0f, 1e-5f}, {1.0f, 0.0053f, 0.0f, 1e-5f}, {34.1f, 0.04f, 13.5f, 0.025f}};

Plane csfFiltered(const Plane& channel, const Csf& csf, double ppd) {
    const double maxB = 0.04; // the widest Gaussian of the three filters sets the one radius
    const int radius = int(std::ceil(3.0 * std::sqrt(maxB / (2.0 * kPi * kPi)) * ppd));
    const double dx = 1.0 / ppd;
    auto gaussian = [&](double b) {
        std::vector<float> k(std::size_t(2 * radius + 1));
        for (int i = -radius; i <= radius; ++i)
            k[std::size_t(i + radius)] = float(std::exp(-kPi * kPi * (i * dx) * (i * dx) / b));
        return k;
    };
    const std::vector<float> k1 = gaussian(csf.b1);
    const double s1 = std::accumulate(k1.begin(), k1.end(), 0.0);
    const double w1 = csf.a1 * std::sqrt(kPi / csf.b1);
    Plane out = convolveSeparable(channel, k1, k1);
    double total = w1 * s1 * s1;
    if (csf.a2 > 0.0f) {
        const std::vector<float> k2 = gaussian(csf.b2);
        const double s2 = std::accumulate(k2.begin(), k2.end(), 0.0);
        const double w2 = csf.a2 * std::sqrt(kPi / csf.b2);
        const Plane second = convolveSeparable(channel, k2, k2);
        for (std::size_t i = 0; i < out.v.size(); ++i)
            out.v[i] = float(w1 * out.v[i] + w2 * second.v[i]);
        total += w2 * s2 * s2;
    } else {
        for (float& v : out.v)
            v = float(w1 * v);
    }
    for (float& v : out.v)
        v = float(v / total);
    return out;
}

// Edge (first derivative) and point (second derivative) detectors of a Gaussian with
// standard deviation 0.5 * 0.082 degrees (paper, section 4.2); positive and negative
// weights each normalized to sum +-1. Both are h(x) * g(y), so they are separable.
struct FeatureKernels {
    std::vector<float> gauss, edge, point;
};

FeatureKernels featureKernels(double ppd) {
    const double sd = 0.5 * 0.082 * ppd;
    const int radius = int(std::ceil(3.0 * sd));
    FeatureKernels k;
    for (int i = -radius; i <= radius; ++i) {
        const double g = std::exp(-(i * i) / (2.0 * sd * sd));
        k.gauss.push_back(float(g));
        k.edge.push_back(float(-i * g));
        k.point.push_back(float((i * i / (sd * sd) - 1.0) * g));
    }
    // The 2D kernel's positive (negative) weights sum to (sum of positive h) x (sum of g).
    const double gSum = std::accumulate(k.gauss.begin(), k.gauss.end(), 0.0);
    for (std::vector<float>* h : {&k.edge, &k.point}) {
        double positive = 0.0, negative = 0.0;
        for (float v : *h)
            (v > 0 ? positive : negative) += v;
        for (float& v : *h)
            v = float(v > 0 ? v / (positive * gSum) : v / (-negative * gSum));
    }
    return k;
}

struct Features {
    Plane edge, point; // magnitudes of the x/y responses
};

Features features(const Plane& luminance, const FeatureKernels& k) {
    const Plane ex = convolveSeparable(luminance, k.edge, k.gauss),
                ey = convolveSeparable(luminance, k.gauss, k.edge);
    const Plane px = convolveSeparable(luminance, k.point, k.gauss),
                py = convolveSeparable(luminance, k.gauss, k.point);
    Features f{Plane(luminance.width, luminance.height), Plane(luminance.width, luminance.height)};
    for (std::size_t i = 0; i < luminance.v.size(); ++i) {
        f.edge.v[i] = std::hypot(ex.v[i], ey.v[i]);
        f.point.v[i] = std::hypot(px.v[i], py.v[i]);
    }
    return f;
}

struct Prepared {
    Plane filtered[3]; // CSF-filtered Y, Cx, Cz
    Plane luminance;   // unfiltered, normalized to [0, 1]: (Y + 16) / 116
};

Prepared prepare(const FloatImage& image, double ppd) {
    const uint32_t w = image.width, h = image.height;
    Prepared p{{Plane(w, h), Plane(w, h), Plane(w, h)}, Plane(w, h)};
    Plane channels[3] = {Plane(w, h), Plane(w, h), Plane(w, h)};
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec3 s = image.pixels[i];
        const glm::vec3 ycxcz =
            xyzToYcxcz(linearRgbToXyz({srgbToLinear(s.r), srgbToLinear(s.g), srgbToLinear(s.b)}));
        for (int c = 0; c < 3; ++c)
            channels[c].v[i] = ycxcz[c];
        p.luminance.v[i] = (ycxcz.x + 16.0f) / 116.0f;
    }
    for (int c = 0; c < 3; ++c)
        p.filtered[c] = csfFiltered(channels[c], kCsf[c], ppd);
    return p;
}

glm::vec3 filteredHuntLab(const Prepared& p, std::size_t i) {
    const glm::vec3 ycxcz(p.filtered[0].v[i], p.filtered[1].v[i], p.filtered[2].v[i]);
    return huntLab(glm::clamp(xyzToLinearRgb(ycxczToXyz(ycxcz)), 0.0f, 1.0f));
}

} // namespace

double flipPixelsPerDegree(double distance, double widthMeters, double horizontalPixels) {
    return distance * (horizontalPixels / widthMeters) * (kPi / 180.0);
}

double FlipMap::mean() const {
    return error.empty() ? 0.0 : std::accumulate(error.begin(), error.end(), 0.0) / double(error.size());
}

FlipMap computeFlip(const FloatImage& reference, const FloatImage& test, double ppd) {
    if (reference.width != test.width || reference.height != test.height)
        throw Error("FLIP: image sizes differ (" + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height) + " vs " + std::to_string(test.width) + "x" +
                    std::to_string(test.height) + ")");
    constexpr float qc = 0.7f, qf = 0.5f, pc = 0.4f, pt = 0.95f;
    const Prepared r = prepare(reference, ppd), t = prepare(test, ppd);
    const FeatureKernels kernels = featureKernels(ppd);
    const Features fr = features(r.luminance, kernels), ft = features(t.luminance, kernels);
    // The largest colour difference, green against blue, maps to 1.
    const float cmax = std::pow(hyab(huntLab({0, 1, 0}), huntLab({0, 0, 1})), qc);
    FlipMap map{reference.width, reference.height, std::vector<float>(reference.pixels.size())};
    for (std::size_t i = 0; i < map.error.size(); ++i) {
        const float de = std::pow(hyab(filteredHuntLab(r, i), filteredHuntLab(t, i)), qc);
        // Small differences spread over [0, pt), large ones compressed into [pt, 1].
        const float colour = de < pc * cmax
                                 ? pt / (pc * cmax) * de
                                 : std::min(1.0f, pt + (de - pc * cmax) / (cmax - pc * cmax) * (1.0f - pt));
        const float feature = std::pow(
            std::max(std::abs(fr.edge.v[i] - ft.edge.v[i]), std::abs(fr.point.v[i] - ft.point.v[i])) /
                std::sqrt(2.0f),
            qf);
        map.error[i] = std::pow(colour, 1.0f - std::min(feature, 1.0f));
    }
    return map;
}

} // namespace glint::io
