#include "graph/detail/plan_key.h"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <utility>

namespace glint::graph {
namespace {

// If one of these fails, a declaration gained a field: hash it below and add its mutation
// to tests/graph/plan_key_test.cpp (which changes every field, one at a time).
static_assert(sizeof(ResourceDecl) == 176, "ResourceDecl changed: update planKey and plan_key_test");
static_assert(sizeof(AccessDecl) == 44, "AccessDecl changed: update planKey and plan_key_test");
static_assert(sizeof(PassDecl) == 72, "PassDecl changed: update planKey and plan_key_test");
static_assert(sizeof(GraphDesc) == 80, "GraphDesc changed: update planKey and plan_key_test");

// Every declaration becomes a fixed pattern of 64-bit words, hashed into four lanes that
// stay in registers. Each lane step folds two words with one 64x64->128-bit multiply (the
// mixing step of wyhash), and the four lanes' multiplies overlap instead of waiting on one
// another. The key is computed every frame over every declaration, so it must cost far less
// than a compile (issue 13).
class Hasher {
public:
    // Eight words: one step of every lane.
    void step8(const uint64_t* w) {
        a_ = fold(a_ ^ w[0], w[1] ^ 0xA0761D6478BD642Full);
        b_ = fold(b_ ^ w[2], w[3] ^ 0xE7037ED1A0B428DBull);
        c_ = fold(c_ ^ w[4], w[5] ^ 0x8EBC6AF09C88C6E3ull);
        d_ = fold(d_ ^ w[6], w[7] ^ 0x589965CC75374CC3ull);
    }
    // Four words: a step of two lanes, then the other two lanes' turn (swapped in).
    void step4(const uint64_t* w) {
        a_ = fold(a_ ^ w[0], w[1] ^ 0xA0761D6478BD642Full);
        b_ = fold(b_ ^ w[2], w[3] ^ 0xE7037ED1A0B428DBull);
        std::swap(a_, c_);
        std::swap(b_, d_);
    }
    uint64_t value() const {
        uint64_t h = 0x243F6A8885A308D3ull;
        for (uint64_t lane : {a_, b_, c_, d_}) {
            h = (h ^ lane) * 0x9E3779B97F4A7C15ull;
            h ^= h >> 31;
        }
        return h;
    }

private:
    static uint64_t fold(uint64_t x, uint64_t y) {
        __extension__ using U128 = unsigned __int128;
        const U128 m = U128(x) * y;
        return uint64_t(m) ^ uint64_t(m >> 64);
    }
    uint64_t a_ = 0x243F6A8885A308D3ull, b_ = 0x13198A2E03707344ull, c_ = 0xA4093822299F31D0ull,
             d_ = 0x082EFA98EC4E6C89ull;
};

uint64_t pack(uint32_t low, uint32_t high) {
    return uint64_t(low) | uint64_t(high) << 32;
}
uint32_t bits(float f) {
    uint32_t b;
    std::memcpy(&b, &f, sizeof(b));
    return b;
}

uint64_t load(const char* p, std::size_t n) {
    uint64_t v = 0;
    std::memcpy(&v, p, n);
    return v;
}

// A name as two words. Up to 16 bytes (most names): its bytes, read with overlapping
// fixed-size loads (no call per name; for a given length the words still determine every
// byte). Longer: a fold of its 8-byte words and its last 8 bytes. The length is hashed
// beside the words, which tells the cases apart.
void nameWords(std::string_view s, uint64_t& first, uint64_t& second) {
    const char* p = s.data();
    const std::size_t n = s.size();
    first = second = 0;
    if (n > 16) {
        uint64_t folded = n;
        for (std::size_t i = 0; i + 8 <= n; i += 8) {
            folded = (folded ^ load(p + i, 8)) * 0xC2B2AE3D27D4EB4Full;
            folded ^= folded >> 31;
        }
        first = folded;
        second = load(p + n - 8, 8);
    } else if (n > 8) {
        first = load(p, 8);
        second = load(p + n - 8, 8);
    } else if (n >= 4) {
        first = load(p, 4) | load(p + n - 4, 4) << 32;
    } else if (n > 0) {
        first =
            uint64_t(uint8_t(p[0])) | uint64_t(uint8_t(p[n / 2])) << 8 | uint64_t(uint8_t(p[n - 1])) << 16;
    }
}

void addResource(Hasher& h, const ResourceDecl& r) {
    const TextureSize& s = r.texture.size;
    const ImportedState& i = r.importedState;
    const uint32_t flags = uint32_t(r.kind) | uint32_t(r.imported) << 1 | uint32_t(r.hasHistory) << 2 |
                           uint32_t(i.hasContent) << 3;
    uint64_t w[16] = {
        pack(flags, uint32_t(r.texture.format)),
        pack(uint32_t(s.mode), s.width),
        pack(s.height, r.texture.mipLevels),
        pack(bits(s.scaleX), bits(s.scaleY)),
        pack(r.texture.layers, uint32_t(r.name.size())),
        uint64_t(r.buffer.size),
        pack(uint32_t(i.initialLayout), uint32_t(i.finalLayout)),
        uint64_t(i.initialStage),
        uint64_t(i.initialAccess),
        uint64_t(i.finalStage),
        uint64_t(i.finalAccess),
        pack(r.importedExtent.width, r.importedExtent.height),
        pack(r.importedMips, r.importedImageUsage),
        pack(r.historyOf, uint32_t(r.historyLayout)),
        0,
        0,
    };
    nameWords(r.name, w[14], w[15]);
    h.step8(w);
    h.step8(w + 8);
}

void addAccess(Hasher& h, const AccessDecl& a) {
    const uint64_t head[4] = {pack(a.resource, a.version),
                              pack(uint32_t(a.access) | uint32_t(a.clear.has_value()) << 8, a.range.baseMip),
                              uint64_t(a.range.mipCount), 0};
    h.step4(head);
    if (a.clear) {
        const ClearValue& c = *a.clear;
        const uint64_t clear[4] = {pack(bits(c.color[0]), bits(c.color[1])),
                                   pack(bits(c.color[2]), bits(c.color[3])), uint64_t(bits(c.depth)), 0};
        h.step4(clear);
    }
}

} // namespace

uint64_t planKey(const GraphDesc& desc, const CompileOptions& options) {
    Hasher h;
    const uint64_t head[4] = {pack(desc.outputExtent.width, desc.outputExtent.height),
                              uint64_t(options.aliasing), uint64_t(desc.resources.size()),
                              uint64_t(desc.passes.size())};
    h.step4(head);
    for (const ResourceDecl& r : desc.resources)
        addResource(h, r);
    for (const PassDecl& p : desc.passes) {
        uint64_t w[4] = {uint64_t(p.name.size()), 0, 0,
                         pack(uint32_t(p.kind) | uint32_t(p.sideEffect) << 8, uint32_t(p.accesses.size()))};
        nameWords(p.name, w[1], w[2]);
        h.step4(w);
        for (const AccessDecl& a : p.accesses)
            addAccess(h, a);
    }
    // Outputs four to a group; the count first, so that trailing zeros are not resource 0.
    uint64_t outputs[4] = {uint64_t(desc.outputs.size()), 0, 0, 0};
    std::size_t at = 1;
    for (const OutputDecl& o : desc.outputs) {
        outputs[at++] = uint64_t(o.resource) + 1;
        if (at == 4) {
            h.step4(outputs);
            outputs[0] = outputs[1] = outputs[2] = outputs[3] = 0;
            at = 0;
        }
    }
    if (at > 0)
        h.step4(outputs);
    return h.value();
}

} // namespace glint::graph
