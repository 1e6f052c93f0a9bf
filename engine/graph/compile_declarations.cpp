// Phase 1a: checks of the declarations themselves, before any version is indexed: names
// that must be unique, imports whose state or usage contradicts how passes use them.
#include "graph/access_info.h"
#include "graph/compile_phases.h"

#include <unordered_map>

namespace glint::graph::detail {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

} // namespace

void checkDeclarations(const GraphDesc& desc) {
    // Pass names label timings, errors and exported plans: two alike make them ambiguous.
    std::unordered_map<std::string_view, PassId> passNames;
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (auto [it, fresh] = passNames.emplace(desc.passes[p].name, p); !fresh)
            fail("two passes are named '" + desc.passes[p].name + "' (passes " + std::to_string(it->second) +
                 " and " + std::to_string(p) + "); pass names must be unique");
    // A history's name is its identity across frames (the executor keeps its images by it).
    std::unordered_map<std::string_view, ResourceId> historyNames;
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        if (res.hasHistory)
            if (auto [it, fresh] = historyNames.emplace(res.name, r); !fresh)
                fail("two history textures are named '" + res.name +
                     "'; a history's name identifies its images across frames, so it must be unique");
        if (res.imported && res.kind == ResourceKind::Texture && res.importedState.hasContent &&
            res.importedState.initialLayout == VK_IMAGE_LAYOUT_UNDEFINED)
            fail(resourceLabel(desc, r) +
                 ": imported with content in layout UNDEFINED, which discards it at the first use; "
                 "give its initialLayout, or set hasContent = false");
    }
    // An import's image was created with fixed usage flags: every access must fit them.
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (a.resource >= desc.resources.size())
                continue; // reported with the accesses
            const ResourceDecl& res = desc.resources[a.resource];
            if (!res.imported || res.kind != ResourceKind::Texture || res.importedImageUsage == 0)
                continue;
            const VkImageUsageFlags needed = accessInfo(a.access, desc.passes[p].kind, res.kind).imageUsage;
            if ((res.importedImageUsage & needed) != needed)
                fail(passLabel(desc, p) + " " + accessName(a.access) + " of " +
                     resourceLabel(desc, a.resource) +
                     ": the imported image was not created with the usage this access needs (missing flags " +
                     std::to_string(needed & ~res.importedImageUsage) + " of VkImageUsageFlagBits)");
        }
}

} // namespace glint::graph::detail
