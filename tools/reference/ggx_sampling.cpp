#include "ggx_sampling.h"

#include <algorithm>
#include <cmath>

namespace glint::reference {
namespace {

constexpr float kPi = 3.14159265359f;

// An orthonormal basis around n (Duff et al., "Building an Orthonormal Basis, Revisited", 2017).
void basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

uint32_t hash(uint32_t x) { // lowbias32 (Wellons)
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

float radicalInverse(uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10f;
}

} // namespace

glm::vec3 sampleVisibleNormal(glm::vec3 n, glm::vec3 v, float alpha, glm::vec2 u) {
    glm::vec3 t, b;
    basis(n, t, b);
    const glm::vec3 ve(glm::dot(v, t), glm::dot(v, b), std::max(glm::dot(v, n), 1e-4f));
    // The view direction in the hemisphere configuration (stretched to alpha = 1).
    const glm::vec3 vh = glm::normalize(glm::vec3(alpha * ve.x, alpha * ve.y, ve.z));
    const float lengthSquared = vh.x * vh.x + vh.y * vh.y;
    const glm::vec3 t1 =
        lengthSquared > 0.0f ? glm::vec3(-vh.y, vh.x, 0.0f) / std::sqrt(lengthSquared) : glm::vec3(1, 0, 0);
    const glm::vec3 t2 = glm::cross(vh, t1);
    const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.0f + vh.z);
    const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * r * std::sin(phi);
    const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
    const glm::vec3 ne = glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(0.0f, nh.z)));
    return glm::normalize(ne.x * t + ne.y * b + ne.z * n);
}

float smithG1(float nDotX, float alpha) {
    if (nDotX <= 0.0f)
        return 0.0f;
    const float a2 = alpha * alpha;
    return 2.0f * nDotX / (nDotX + std::sqrt(a2 + (1.0f - a2) * nDotX * nDotX));
}

glm::vec2 hammersley(uint32_t index, uint32_t count, glm::vec2 rotation) {
    const glm::vec2 p((float(index) + 0.5f) / float(count), radicalInverse(index));
    return glm::fract(p + rotation);
}

glm::vec2 pixelRotation(uint32_t x, uint32_t y) {
    const uint32_t h1 = hash(x * 0x9E3779B9u ^ hash(y + 0x632BE5ABu));
    const uint32_t h2 = hash(h1 ^ 0x85EBCA6Bu);
    return {float(h1 >> 8) / 16777216.0f, float(h2 >> 8) / 16777216.0f};
}

} // namespace glint::reference
