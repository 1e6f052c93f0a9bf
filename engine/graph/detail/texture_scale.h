#pragma once
// One rounding rule for output-relative texture sizes, shared by textureExtent(), the
// compiler's per-resource step and the declaration checks, so they cannot disagree.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glint::graph::detail {

// max(1, lround(double(base) * scale)). For a product in [0, 2^52), x - trunc(x) is exact, so
// truncation plus "fraction >= 0.5" is lround's round-half-away-from-zero without the libm
// call (two per relative texture, every frame); anything else goes to std::lround.
inline uint32_t scaledDimension(uint32_t base, float scale) {
    const double x = static_cast<double>(base) * scale;
    long rounded;
    if (x >= 0.0 && x < 4503599627370496.0) {
        const auto whole = static_cast<long>(x);
        rounded = x - static_cast<double>(whole) >= 0.5 ? whole + 1 : whole;
    } else {
        rounded = std::lround(x);
    }
    return std::max(1u, static_cast<uint32_t>(rounded));
}

} // namespace glint::graph::detail
