#include "graph/detail/plan_snapshot.h"

#include <array>
#include <bit>
#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <type_traits>
#include <utility>

namespace glint::graph {
namespace {

// The comparison reads declarations as bytes and masks out the padding between fields
// (whose bytes are whatever the last writer left: equal declarations may differ there).
// The masks are built from the field lists below; if a declaration gains a field these
// asserts fail: list it here and add its mutation to tests/graph/plan_snapshot_test.cpp
// (which changes every field, one at a time).
static_assert(sizeof(ResourceDecl) == 176, "ResourceDecl changed: update PlanSnapshot and its test");
static_assert(sizeof(AccessDecl) == 44, "AccessDecl changed: update PlanSnapshot and its test");
static_assert(sizeof(PassDecl) == 72, "PassDecl changed: update PlanSnapshot and its test");
static_assert(sizeof(GraphDesc) == 80, "GraphDesc changed: update PlanSnapshot and its test");
static_assert(sizeof(ClearValue) == 5 * sizeof(float), "ClearValue has padding: compare it field by field");
static_assert(std::is_standard_layout_v<ResourceDecl> && std::is_standard_layout_v<AccessDecl>);
static_assert(std::is_trivially_copyable_v<AccessDecl>);
static_assert(std::endian::native == std::endian::little, "the masks assume little-endian words");

struct Field {
    std::size_t offset, size;
};
#define GLINT_FIELD(T, member)                                                                               \
    Field {                                                                                                  \
        offsetof(T, member), sizeof(std::declval<T&>().member)                                               \
    }

// A mask of `Words` 64-bit words over the bytes [from, from + 8 * Words) of a declaration:
// all-ones on the bytes of the listed fields, zero on padding.
template <std::size_t Words>
constexpr std::array<uint64_t, Words> maskOf(std::size_t from, std::initializer_list<Field> fields) {
    std::array<uint64_t, Words> mask{};
    for (const Field& f : fields)
        for (std::size_t b = f.offset - from; b < f.offset - from + f.size; ++b)
            mask[b / 8] |= uint64_t(0xFF) << (8 * (b % 8));
    return mask;
}
constexpr bool inside(std::size_t from, std::size_t bytes, std::initializer_list<Field> fields) {
    for (const Field& f : fields)
        if (f.offset < from || f.offset + f.size > from + bytes)
            return false;
    return true;
}
constexpr std::size_t bytesOf(std::initializer_list<Field> fields) {
    std::size_t n = 0;
    for (const Field& f : fields)
        n += f.size;
    return n;
}

// Every ResourceDecl field after its name.
constexpr std::size_t kResourceFieldsAt = sizeof(std::string);
constexpr std::initializer_list<Field> kResourceFields = {
    GLINT_FIELD(ResourceDecl, kind),
    GLINT_FIELD(ResourceDecl, texture.format),
    GLINT_FIELD(ResourceDecl, texture.size.mode),
    GLINT_FIELD(ResourceDecl, texture.size.width),
    GLINT_FIELD(ResourceDecl, texture.size.height),
    GLINT_FIELD(ResourceDecl, texture.size.scaleX),
    GLINT_FIELD(ResourceDecl, texture.size.scaleY),
    GLINT_FIELD(ResourceDecl, texture.mipLevels),
    GLINT_FIELD(ResourceDecl, texture.layers),
    GLINT_FIELD(ResourceDecl, buffer.size),
    GLINT_FIELD(ResourceDecl, imported),
    GLINT_FIELD(ResourceDecl, importedState.initialLayout),
    GLINT_FIELD(ResourceDecl, importedState.initialStage),
    GLINT_FIELD(ResourceDecl, importedState.initialAccess),
    GLINT_FIELD(ResourceDecl, importedState.finalLayout),
    GLINT_FIELD(ResourceDecl, importedState.finalStage),
    GLINT_FIELD(ResourceDecl, importedState.finalAccess),
    GLINT_FIELD(ResourceDecl, importedState.hasContent),
    GLINT_FIELD(ResourceDecl, importedExtent.width),
    GLINT_FIELD(ResourceDecl, importedExtent.height),
    GLINT_FIELD(ResourceDecl, importedMips),
    GLINT_FIELD(ResourceDecl, importedImageUsage),
    GLINT_FIELD(ResourceDecl, historyOf),
    GLINT_FIELD(ResourceDecl, hasHistory),
    GLINT_FIELD(ResourceDecl, historyLayout),
};
constexpr std::size_t kResourceFieldBytes = sizeof(ResourceDecl) - kResourceFieldsAt;
static_assert(offsetof(ResourceDecl, name) == 0 && offsetof(ResourceDecl, kind) == kResourceFieldsAt);
static_assert(kResourceFieldBytes == sizeof(PlanSnapshot::Resource::fields));
static_assert(inside(kResourceFieldsAt, kResourceFieldBytes, kResourceFields));
static_assert(bytesOf(kResourceFields) == 111, "a ResourceDecl field is missing from the list");
alignas(16) constexpr std::array<uint64_t, kResourceFieldBytes / 8> kResourceMask =
    maskOf<kResourceFieldBytes / 8>(kResourceFieldsAt, kResourceFields);

// An AccessDecl's first 32 bytes, as far as they are fields: the clear value's bytes are
// compared on their own, and only while it is engaged.
constexpr std::initializer_list<Field> kAccessHead = {
    GLINT_FIELD(AccessDecl, resource),       GLINT_FIELD(AccessDecl, version),
    GLINT_FIELD(AccessDecl, access),         GLINT_FIELD(AccessDecl, range.baseMip),
    GLINT_FIELD(AccessDecl, range.mipCount),
};
static_assert(inside(0, 20, kAccessHead) && offsetof(AccessDecl, clear) == 20 && bytesOf(kAccessHead) == 17,
              "an AccessDecl field is missing from the comparison");
alignas(32) constexpr std::array<uint64_t, 4> kAccessMask = maskOf<4>(0, kAccessHead);

// 32 or 16 bytes at a time: a load, a xor and a mask per chunk, the differences or-ed
// together (no branch per field). Where the CPU has AVX2 (GLINT_VECTOR_CLONES) a chunk of
// 32 is one instruction each, else two.
__extension__ using Wide = uint64_t __attribute__((vector_size(32)));
__extension__ using Narrow = uint64_t __attribute__((vector_size(16)));
// (Vectors pass by reference: a 32-byte vector returned by value would have a different
// ABI with and without AVX, which GCC warns about even where everything is inlined.)
template <class V>
[[gnu::always_inline]] inline void addDiff(V& diff, const void* a, const void* b, const uint64_t* mask) {
    V x, y, m;
    std::memcpy(&x, a, sizeof(V));
    std::memcpy(&y, b, sizeof(V));
    std::memcpy(&m, mask, sizeof(V));
    diff |= (x ^ y) & m;
}

// Whether every bit of both differences is zero: the halves or-ed as vectors first (one
// extract), then the two words.
[[gnu::always_inline]] inline bool none(const Wide& wide, const Narrow& narrow) {
    const Narrow low = __builtin_shufflevector(wide, wide, 0, 1);
    const Narrow high = __builtin_shufflevector(wide, wide, 2, 3);
    const Narrow all = low | high | narrow;
    return (all[0] | all[1]) == 0;
}

[[gnu::always_inline]] inline bool sameResourceFields(const ResourceDecl& decl, const unsigned char* saved) {
    static_assert(kResourceFieldBytes == 4 * 32 + 16);
    const auto* now = reinterpret_cast<const unsigned char*>(&decl) + kResourceFieldsAt;
    const uint64_t* mask = kResourceMask.data();
    Wide wide = {0, 0, 0, 0};
    addDiff(wide, now, saved, mask);
    addDiff(wide, now + 32, saved + 32, mask + 4);
    addDiff(wide, now + 64, saved + 64, mask + 8);
    addDiff(wide, now + 96, saved + 96, mask + 12);
    Narrow narrow = {0, 0};
    addDiff(narrow, now + 128, saved + 128, mask + 16);
    return none(wide, narrow);
}

[[gnu::always_inline]] inline bool sameAccess(const AccessDecl& a, const AccessDecl& b) {
    Wide head = {0, 0, 0, 0};
    addDiff(head, &a, &b, kAccessMask.data());
    if (!none(head, Narrow{0, 0}) || a.clear.has_value() != b.clear.has_value())
        return false;
    // Bit for bit, like every float here: -0 and +0 clear to different bytes.
    return !a.clear || std::memcmp(&*a.clear, &*b.clear, sizeof(ClearValue)) == 0;
}

[[gnu::always_inline]] inline uint64_t loadWord(const char* p, std::size_t n) {
    uint64_t v = 0;
    std::memcpy(&v, p, n);
    return v;
}

// Up to 16 bytes as two words, read with fixed-size overlapping loads (no call per name);
// for a given length the words determine every byte.
[[gnu::always_inline]] inline void nameWords(const char* p, std::size_t n, uint64_t& first,
                                             uint64_t& second) {
    first = second = 0;
    if (n > 8) {
        first = loadWord(p, 8);
        second = loadWord(p + n - 8, 8);
    } else if (n >= 4) {
        first = loadWord(p, 4) | loadWord(p + n - 4, 4) << 32;
    } else if (n > 0) {
        first =
            uint64_t(uint8_t(p[0])) | uint64_t(uint8_t(p[n / 2])) << 8 | uint64_t(uint8_t(p[n - 1])) << 16;
    }
}

// `longNames`: the saved names longer than 16 bytes.
[[gnu::always_inline]] inline bool sameName(const PlanSnapshot::Name& saved, const std::string& name,
                                            const char* longNames) {
    const std::size_t n = name.size();
    if (n != saved.size)
        return false;
    if (n > 16) [[unlikely]]
        return std::memcmp(longNames + saved.longAt, name.data(), n) == 0;
    uint64_t first, second;
    nameWords(name.data(), n, first, second);
    return ((first ^ saved.first) | (second ^ saved.second)) == 0;
}

// A name as saved; `longNames` takes a name longer than 16 bytes.
[[gnu::always_inline]] inline PlanSnapshot::Name keep(const std::string& name, std::vector<char>& longNames) {
    PlanSnapshot::Name kept;
    kept.size = name.size();
    if (name.size() > 16) [[unlikely]] {
        kept.longAt = longNames.size();
        longNames.insert(longNames.end(), name.begin(), name.end());
    } else {
        nameWords(name.data(), name.size(), kept.first, kept.second);
    }
    return kept;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GLINT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define GLINT_VECTOR_CLONES
#endif

// Every resource and pass (with its accesses) of `desc` against the saved records, whose
// counts the caller has compared.
GLINT_VECTOR_CLONES bool sameRecords(const GraphDesc& desc, const PlanSnapshot::Resource* resources,
                                     const PlanSnapshot::Pass* passes, const AccessDecl* accesses,
                                     const char* longNames) {
    for (const ResourceDecl& now : desc.resources) {
        const PlanSnapshot::Resource& saved = *resources++;
        if (!sameResourceFields(now, saved.fields) || !sameName(saved.name, now.name, longNames))
            return false;
    }
    for (const PassDecl& now : desc.passes) {
        const PlanSnapshot::Pass& saved = *passes++;
        if (now.kind != saved.kind || now.sideEffect != saved.sideEffect ||
            now.accesses.size() != saved.accessCount || !sameName(saved.name, now.name, longNames))
            return false;
        const AccessDecl* was = accesses + saved.firstAccess;
        for (const AccessDecl& a : now.accesses)
            if (!sameAccess(a, *was++))
                return false;
    }
    return true;
}

} // namespace

bool PlanSnapshot::matches(const GraphDesc& desc, const CompileOptions& options) const {
    if (!valid_ || options.aliasing != options_.aliasing || !(desc.outputExtent == outputExtent_) ||
        desc.resources.size() != resources_.size() || desc.passes.size() != passes_.size() ||
        desc.outputs.size() != outputs_.size())
        return false;
    for (std::size_t o = 0; o < outputs_.size(); ++o)
        if (desc.outputs[o].resource != outputs_[o].resource)
            return false;
    return sameRecords(desc, resources_.data(), passes_.data(), accesses_.data(), names_.data());
}

void PlanSnapshot::save(const GraphDesc& desc, const CompileOptions& options) {
    valid_ = false; // until the copy is whole
    options_ = options;
    outputExtent_ = desc.outputExtent;
    names_.clear();
    imports_.clear();
    resources_.resize(desc.resources.size());
    Resource* saved = resources_.data();
    for (const ResourceDecl& decl : desc.resources) {
        saved->name = keep(decl.name, names_);
        std::memcpy(saved->fields, reinterpret_cast<const unsigned char*>(&decl) + kResourceFieldsAt,
                    kResourceFieldBytes);
        if (decl.imported)
            imports_.push_back(static_cast<ResourceId>(saved - resources_.data()));
        ++saved;
    }
    std::size_t accessCount = 0;
    for (const PassDecl& decl : desc.passes)
        accessCount += decl.accesses.size();
    accesses_.resize(accessCount);
    passes_.resize(desc.passes.size());
    Pass* pass = passes_.data();
    AccessDecl* access = accesses_.data();
    for (const PassDecl& decl : desc.passes) {
        *pass++ = {keep(decl.name, names_), decl.kind, decl.sideEffect,
                   static_cast<uint32_t>(access - accesses_.data()),
                   static_cast<uint32_t>(decl.accesses.size())};
        for (const AccessDecl& a : decl.accesses) // a handful: element copies, no memmove call
            *access++ = a;
    }
    outputs_.assign(desc.outputs.begin(), desc.outputs.end());
    valid_ = true;
}

} // namespace glint::graph
