#pragma once
// Names of reused declarations (RenderGraph keeps last frame's in place): the same index
// usually gets the same name again, which is then compared and left as it is.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace glint::graph::detail {

template <class T> T loadBytes(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

// a[0, n) == b[0, n) for names: up to 16 bytes with two overlapping loads per side, no
// memcmp call.
inline bool sameBytes(const char* a, const char* b, std::size_t n) {
    if (n >= 8) {
        if (n > 16)
            return std::memcmp(a, b, n) == 0;
        return loadBytes<uint64_t>(a) == loadBytes<uint64_t>(b) &&
               loadBytes<uint64_t>(a + n - 8) == loadBytes<uint64_t>(b + n - 8);
    }
    if (n >= 4)
        return loadBytes<uint32_t>(a) == loadBytes<uint32_t>(b) &&
               loadBytes<uint32_t>(a + n - 4) == loadBytes<uint32_t>(b + n - 4);
    return n == 0 || (a[0] == b[0] && a[n / 2] == b[n / 2] && a[n - 1] == b[n - 1]);
}

// A reused declaration usually had the same name last frame: then it is left as it is.
inline void assignName(std::string& to, std::string_view name) {
    if (to.size() == name.size() && sameBytes(to.data(), name.data(), name.size()))
        return;
    to.assign(name.data(), name.size());
}

} // namespace glint::graph::detail
