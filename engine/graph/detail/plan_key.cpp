#include "graph/detail/plan_key.h"

#include <cstring>
#include <string_view>

namespace glint::graph {
namespace {

// If one of these fails, a declaration gained a field: hash it below and add its mutation
// to tests/graph/plan_key_test.cpp (which changes every field, one at a time).
static_assert(sizeof(ResourceDecl) == 176, "ResourceDecl changed: update planKey and plan_key_test");
static_assert(sizeof(AccessDecl) == 44, "AccessDecl changed: update planKey and plan_key_test");
static_assert(sizeof(PassDecl) == 72, "PassDecl changed: update planKey and plan_key_test");
static_assert(sizeof(GraphDesc) == 80, "GraphDesc changed: update planKey and plan_key_test");

// One multiply per 64-bit word, spread over four independent lanes so that the multiplies
// overlap instead of waiting on each other (the key is computed every frame over every
// declaration, so it must cost far less than a compile).
class Hasher {
public:
    void add(uint64_t v) {
        uint64_t& lane = lanes_[next_++ & 3];
        lane = (lane ^ v) * 0x9E3779B97F4A7C15ull;
        lane ^= lane >> 29;
    }
    void add(float f) {
        uint32_t bits;
        std::memcpy(&bits, &f, sizeof(bits));
        add(uint64_t(bits));
    }
    void add(std::string_view s) {
        uint64_t folded = s.size();
        std::size_t i = 0;
        for (; i + 8 <= s.size(); i += 8) {
            uint64_t word;
            std::memcpy(&word, s.data() + i, 8);
            folded = (folded ^ word) * 0xC2B2AE3D27D4EB4Full;
            folded ^= folded >> 31;
        }
        uint64_t tail = 0;
        std::memcpy(&tail, s.data() + i, s.size() - i);
        add(folded);
        add(tail);
    }
    // Two 32-bit values per word.
    void add2(uint32_t a, uint32_t b) { add(uint64_t(a) | uint64_t(b) << 32); }
    uint64_t value() const {
        uint64_t h = 0x243F6A8885A308D3ull;
        for (uint64_t lane : lanes_) {
            h = (h ^ lane) * 0x9E3779B97F4A7C15ull;
            h ^= h >> 31;
        }
        return h;
    }

private:
    uint64_t lanes_[4] = {0x243F6A8885A308D3ull, 0x13198A2E03707344ull, 0xA4093822299F31D0ull,
                          0x082EFA98EC4E6C89ull};
    uint32_t next_ = 0;
};

void addResource(Hasher& h, const ResourceDecl& r) {
    h.add(r.name);
    h.add2(uint32_t(r.kind), uint32_t(r.texture.format));
    const TextureSize& s = r.texture.size;
    h.add2(uint32_t(s.mode), s.width);
    h.add2(s.height, r.texture.mipLevels);
    h.add(s.scaleX);
    h.add(s.scaleY);
    h.add2(r.texture.layers,
           uint32_t(r.imported) | uint32_t(r.hasHistory) << 1 | uint32_t(r.importedState.hasContent) << 2);
    h.add(uint64_t(r.buffer.size));
    const ImportedState& i = r.importedState;
    h.add2(uint32_t(i.initialLayout), uint32_t(i.finalLayout));
    h.add(uint64_t(i.initialStage));
    h.add(uint64_t(i.initialAccess));
    h.add(uint64_t(i.finalStage));
    h.add(uint64_t(i.finalAccess));
    h.add2(r.importedExtent.width, r.importedExtent.height);
    h.add2(r.importedMips, r.importedImageUsage);
    h.add2(r.historyOf, uint32_t(r.historyLayout));
}

void addAccess(Hasher& h, const AccessDecl& a) {
    h.add2(a.resource, a.version);
    h.add2(uint32_t(a.access) | uint32_t(a.clear.has_value()) << 8, a.range.baseMip);
    h.add(uint64_t(a.range.mipCount));
    if (a.clear) {
        for (float c : a.clear->color)
            h.add(c);
        h.add(a.clear->depth);
    }
}

} // namespace

uint64_t planKey(const GraphDesc& desc, const CompileOptions& options) {
    Hasher h;
    h.add2(desc.outputExtent.width, desc.outputExtent.height);
    h.add(uint64_t(options.aliasing));
    h.add(uint64_t(desc.resources.size()));
    for (const ResourceDecl& r : desc.resources)
        addResource(h, r);
    h.add(uint64_t(desc.passes.size()));
    for (const PassDecl& p : desc.passes) {
        h.add(p.name);
        h.add(uint64_t(uint32_t(p.kind) | uint32_t(p.sideEffect) << 8));
        h.add(uint64_t(p.accesses.size()));
        for (const AccessDecl& a : p.accesses)
            addAccess(h, a);
    }
    h.add(uint64_t(desc.outputs.size()));
    for (const OutputDecl& o : desc.outputs)
        h.add(uint64_t(o.resource));
    return h.value();
}

} // namespace glint::graph
