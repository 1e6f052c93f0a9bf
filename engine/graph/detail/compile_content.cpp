// Phase 1b: content per mip. Which pass's write each version holds in each mip, and the
// checks that need it: reads of content nobody produced, a pass reading its own output,
// outputs nothing writes. A write covers only the mips it names, so clearing mip 1 keeps
// mip 0's producer (and keeps it alive through culling).
#include "graph/detail/compile_phases.h"

namespace glint::graph::detail {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

} // namespace

bool hasInitialContent(const ResourceDecl& r) {
    return (r.imported && r.importedState.hasContent) || r.historyOf != kInvalidId;
}

void trackContent(const GraphDesc& desc, const std::vector<ResourceFacts>& facts, GraphIndex& index) {
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        auto& versions = index.versions[r];
        const uint32_t mips = index.mips[r];
        for (std::size_t v = 0; v < versions.size(); ++v) {
            if (v == 0) {
                versions[0].content.resize(mips);
                for (uint32_t m = 0; m < mips; ++m)
                    versions[0].content[m] = kInvalidId;
                continue;
            }
            const VersionUse& before = versions[v - 1];
            VersionUse& now = versions[v];
            // Element by element: most resources have one mip, where a copy assignment's
            // memmove call costs more than the copy.
            now.content.resize(mips);
            const PassId producer = now.producer;
            for (uint32_t m = 0; m < mips; ++m)
                now.content[m] = before.content[m];
            if (producer == kInvalidId)
                continue;
            for (uint32_t m = 0; m < before.overwritten.size(); ++m)
                if (before.overwritten[m])
                    now.content[m] = producer;
        }
    }
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (!needsContent(a))
                continue;
            const VersionUse& version = index.versions[a.resource][a.version];
            if (a.version > 0 && version.producer == kInvalidId)
                fail(passLabel(desc, p) + " uses version " + std::to_string(a.version) + " of " +
                     resourceLabel(desc, a.resource) + ", which no pass writes");
            if (version.producer == p)
                fail(passLabel(desc, p) + " reads its own output: version " + std::to_string(a.version) +
                     " of " + resourceLabel(desc, a.resource) +
                     " is written by this same pass (read the handle it was given, or write all mips "
                     "through one handle)");
            if (!readsContent(a) || facts[a.resource].initialContent)
                continue;
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, index.mips[a.resource]); ++m) {
                if (version.content[m] != kInvalidId)
                    continue;
                if (a.version == 0)
                    fail(passLabel(desc, p) + " reads " + resourceLabel(desc, a.resource) +
                         ", but no pass writes it (and it is not imported with content)");
                fail(passLabel(desc, p) + " reads mip " + std::to_string(m) + " of " +
                     resourceLabel(desc, a.resource) + " (version " + std::to_string(a.version) +
                     "), but no earlier pass writes that mip");
            }
        }
    for (const OutputDecl& o : desc.outputs) {
        bool written = false;
        for (const VersionUse& v : index.versions[o.resource])
            written |= v.producer != kInvalidId;
        if (!written)
            fail(resourceLabel(desc, o.resource) + " is marked as an output, but no pass writes it");
    }
}

} // namespace glint::graph::detail
