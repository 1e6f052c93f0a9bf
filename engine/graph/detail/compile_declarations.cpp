// Phase 1a: checks of the declarations themselves, before any error of the accesses is
// reported: names that must be unique, imports whose content state contradicts their layout.
// A frame whose pass names are the last unique ones is not hashed: validate()'s access walk
// compares them byte for byte on its way over the passes.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"
#include "graph/detail/name_bytes.h"

#include <cstdint>
#include <cstring>

namespace glint::graph::detail {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

// Eight bytes per multiply (std::hash<string_view> costs several times more on the short
// names passes have). Only the slot order depends on it, never which duplicate is reported.
[[gnu::always_inline]] inline std::size_t nameHash(std::string_view name) {
    uint64_t h = name.size() * 0x9E3779B97F4A7C15ull;
    std::size_t i = 0;
    for (; i + 8 <= name.size(); i += 8) {
        uint64_t word;
        std::memcpy(&word, name.data() + i, 8);
        h = (h ^ word) * 0xBF58476D1CE4E5B9ull;
        h ^= h >> 31;
    }
    uint64_t tail = 0;
    if (name.size() - i >= 4) { // two overlapping 4-byte loads instead of a byte loop
        uint32_t first, last;
        std::memcpy(&first, name.data() + i, 4);
        std::memcpy(&last, name.data() + name.size() - 4, 4);
        tail = (uint64_t(first) << 32) | last;
    } else
        for (; i < name.size(); ++i)
            tail = (tail << 8) | static_cast<unsigned char>(name[i]);
    h = (h ^ tail) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 29));
}

void saveNames(const GraphDesc& desc, Workspace& ws) {
    std::size_t total = 0;
    for (const PassDecl& pass : desc.passes)
        total += pass.name.size();
    if (total > UINT32_MAX)
        return; // offsets would not fit: hash again next time
    ws.passNameBytes.resize(total);
    ws.passNameEnd.resize(desc.passes.size());
    char* const bytes = ws.passNameBytes.data();
    uint32_t end = 0;
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        const std::string& name = desc.passes[p].name;
        std::memcpy(bytes + end, name.data(), name.size());
        end += static_cast<uint32_t>(name.size());
        ws.passNameEnd[p] = end;
    }
    ws.passNamesUnique = true;
}

} // namespace

void NameTable::reset(std::size_t names) {
    std::size_t capacity = 16;
    while (capacity < names * 2)
        capacity *= 2;
    if (slots_.size() != capacity || ++generation_ == 0) {
        slots_.assign(capacity, Slot{});
        generation_ = 1;
    }
    mask_ = capacity - 1;
}

[[gnu::always_inline]] inline uint32_t NameTable::insert(std::string_view name, uint32_t id) {
    const std::size_t hash = nameHash(name);
    const auto hash32 = static_cast<uint32_t>(hash >> 32);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
        Slot& slot = slots_[i];
        if (slot.generation != generation_) {
            slot = {name, id, hash32, generation_};
            return kInvalidId;
        }
        if (slot.hash == hash32 && slot.key == name)
            return slot.id;
    }
}

void checkPassNames(const GraphDesc& desc, Workspace& ws) {
    // Pass names label timings, errors and exported plans: two alike make them ambiguous.
    ws.passNamesUnique = false;
    ws.names.reset(desc.passes.size());
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (const uint32_t first = ws.names.insert(desc.passes[p].name, p); first != kInvalidId)
            fail("two passes are named '" + desc.passes[p].name + "' (passes " + std::to_string(first) +
                 " and " + std::to_string(p) + "); pass names must be unique");
    saveNames(desc, ws);
}

void checkHistoriesAndImports(const GraphDesc& desc, Workspace& ws) {
    // A history's name is its identity across frames (the executor keeps its images by it).
    // indexResources() counted the histories and saw whether an import has content in UNDEFINED.
    if (ws.histories == 0 && !ws.undefinedImport)
        return;
    ws.historyNames.reset(ws.histories);
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        if (res.hasHistory && ws.historyNames.insert(res.name, r) != kInvalidId)
            fail("two history textures are named '" + res.name +
                 "'; a history's name identifies its images across frames, so it must be unique");
        if (res.imported && res.kind == ResourceKind::Texture && res.importedState.hasContent &&
            res.importedState.initialLayout == VK_IMAGE_LAYOUT_UNDEFINED)
            fail(resourceLabel(desc, r) +
                 ": imported with content in layout UNDEFINED, which discards it at the first use; "
                 "give its initialLayout, or set hasContent = false");
    }
    // Whether every access fits an import's usage flags is checked with the accesses.
}

} // namespace glint::graph::detail
