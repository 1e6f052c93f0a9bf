#pragma once
// Internal: byte comparison for the short names of passes and resources, inline for the
// per-pass loops that compare a frame's names with the last compile's.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace glint::graph::detail {

// Whether n bytes at a and b are equal: word loads, the last one overlapping (names are
// short, and a call to memcmp would cost more than the compare).
[[gnu::always_inline]] inline bool sameBytes(const char* a, const char* b, std::size_t n) {
    auto load8 = [](const char* p) {
        uint64_t v;
        std::memcpy(&v, p, 8);
        return v;
    };
    auto load4 = [](const char* p) {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    };
    uint64_t diff = 0;
    if (n >= 8) {
        for (std::size_t i = 0; i + 8 < n; i += 8)
            diff |= load8(a + i) ^ load8(b + i);
        diff |= load8(a + n - 8) ^ load8(b + n - 8);
    } else if (n >= 4)
        diff = (load4(a) ^ load4(b)) | (load4(a + n - 4) ^ load4(b + n - 4));
    else
        for (std::size_t i = 0; i < n; ++i)
            diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    return diff == 0;
}

} // namespace glint::graph::detail
