// Phase 1, failure path: the checks of validate() after the declaration checks, one by one
// in the order they report, each with its message. validate() runs cheap detectors over
// flat records and comes here only when one of them fired, so a graph with several errors
// reports the same first one however the fast path is arranged. Slow on purpose (a vector
// per version, a scan per access): it runs once per rejected graph, never per frame.
#include "gpu/format.h"
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <optional>

namespace glint::graph::detail {
namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

// An import's image was created with fixed usage flags: every access must fit them.
void checkImportUsage(const GraphDesc& desc) {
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

void checkAccessAgainstFormat(const GraphDesc& desc, const Workspace& ws, PassId p, const AccessDecl& a) {
    const ResourceKind kind = ws.facts[a.resource].kind;
    auto where = [&] {
        return passLabel(desc, p) + " " + accessName(a.access) + " of " + resourceLabel(desc, a.resource);
    };
    if (!validFor(a.access, kind))
        fail(where() + ": access is not valid for a " +
             (kind == ResourceKind::Texture ? "texture" : "buffer"));
    if (isAttachment(a.access) && desc.passes[p].kind != PassKind::Graphics)
        fail(where() + ": attachments need a graphics pass");
    if (kind != ResourceKind::Texture)
        return;
    const gpu::FormatInfo* info = ws.formats[a.resource];
    if (info == nullptr) {
        try {
            info = &gpu::formatInfo(desc.resources[a.resource].texture.format);
        } catch (const Error& e) {
            fail(resourceLabel(desc, a.resource) + ": " + e.what());
        }
    }
    auto fmt = [&] { return std::string(info->name); };
    switch (a.access) {
    case Access::StorageRead:
    case Access::StorageWrite:
    case Access::StorageReadWrite:
        if (info->depth)
            fail(where() + ": storage access to depth format " + fmt());
        if (!info->storageCapable)
            fail(where() + ": format " + fmt() + " cannot be a storage image");
        break;
    case Access::ColorAttachment:
        if (info->depth)
            fail(where() + ": color attachment with depth format " + fmt());
        break;
    case Access::DepthAttachment:
    case Access::DepthRead:
        if (!info->depth)
            fail(where() + ": depth attachment with color format " + fmt());
        break;
    default:
        break;
    }
    const uint32_t mips = ws.index.mips[a.resource];
    if (a.range.baseMip >= mips ||
        (a.range.mipCount != kAllMips && a.range.baseMip + a.range.mipCount > mips))
        fail(where() + ": mip range starting at " + std::to_string(a.range.baseMip) + " exceeds its " +
             std::to_string(mips) + " mip level(s)");
    if (isAttachment(a.access) && a.range.mipCount != 1 && mips > 1)
        fail(where() + ": an attachment must name exactly one mip");
}

// Same subresource in two layouts within one pass is impossible to satisfy; attachments of
// one pass must have one extent.
void checkPassConsistency(const GraphDesc& desc, const Workspace& ws, PassId p) {
    const PassDecl& pass = desc.passes[p];
    const std::vector<AccessDecl>& accesses = pass.accesses;
    std::optional<std::pair<Extent, ResourceId>> attachmentExtent;
    for (std::size_t i = 0; i < accesses.size(); ++i) {
        const AccessDecl& a = accesses[i];
        if (ws.facts[a.resource].kind != ResourceKind::Texture)
            continue;
        const VkImageLayout layout = accessInfo(a.access, pass.kind, ResourceKind::Texture).layout;
        const uint32_t mips = ws.index.mips[a.resource];
        for (uint32_t m = a.range.baseMip; m < mipEnd(a, mips); ++m)
            // The earliest access naming this mip: every later one either matched its layout
            // or failed here already.
            for (std::size_t j = 0; j < i; ++j) {
                const AccessDecl& b = accesses[j];
                if (b.resource != a.resource || m < b.range.baseMip || m >= mipEnd(b, mips))
                    continue;
                if (accessInfo(b.access, pass.kind, ResourceKind::Texture).layout != layout)
                    fail(passLabel(desc, p) + " uses mip " + std::to_string(m) + " of " +
                         resourceLabel(desc, a.resource) + " as both " + accessName(b.access) + " and " +
                         accessName(a.access) + ", which need different image layouts");
                break;
            }
        if (isAttachment(a.access)) {
            const Extent base = ws.index.extents[a.resource];
            const Extent e{std::max(1u, base.width >> a.range.baseMip),
                           std::max(1u, base.height >> a.range.baseMip)};
            if (!attachmentExtent)
                attachmentExtent = {e, a.resource};
            else if (!(attachmentExtent->first == e))
                fail(passLabel(desc, p) + ": attachment " + resourceLabel(desc, a.resource) + " is " +
                     std::to_string(e.width) + "x" + std::to_string(e.height) + " but " +
                     resourceLabel(desc, attachmentExtent->second) + " is " +
                     std::to_string(attachmentExtent->first.width) + "x" +
                     std::to_string(attachmentExtent->first.height) + "; attachments of one pass must match");
        }
    }
}

struct Version {
    PassId producer = kInvalidId;
    std::vector<PassId> content;      // per mip
    std::vector<uint8_t> overwritten; // per mip: whether the write of this version covers it
};

} // namespace

void reportFirstError(const GraphDesc& desc, const Workspace& ws) {
    checkImportUsage(desc);
    const std::size_t resourceCount = desc.resources.size();
    for (const OutputDecl& o : desc.outputs)
        if (o.resource >= resourceCount)
            fail("output names an unknown resource id " + std::to_string(o.resource));

    // Versions count the writes before them, and each version past 0 needs a write of the
    // one before, so none can exceed the number of accesses; a larger one (a hand-built
    // desc, 0xFFFFFFFF) would size the version table by it, or wrap version + 1 to 0.
    std::size_t accessCount = 0;
    for (const PassDecl& pass : desc.passes)
        accessCount += pass.accesses.size();
    std::vector<std::vector<Version>> versions(resourceCount);
    for (const PassDecl& pass : desc.passes)
        for (const AccessDecl& a : pass.accesses)
            if (a.resource < resourceCount && a.version <= accessCount)
                versions[a.resource].resize(std::max<std::size_t>(versions[a.resource].size(),
                                                                  a.version + (isWrite(a.access) ? 2 : 1)));
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (a.resource >= resourceCount)
                fail(passLabel(desc, p) + " accesses an unknown resource id " + std::to_string(a.resource));
            if (a.version > accessCount)
                fail(passLabel(desc, p) + " " + accessName(a.access) + " of " +
                     resourceLabel(desc, a.resource) + ": version " + std::to_string(a.version) +
                     " cannot exist (the graph has " + std::to_string(accessCount) +
                     " access(es), so no chain of writes reaches it)");
            checkAccessAgainstFormat(desc, ws, p, a);
            if (!isWrite(a.access))
                continue;
            Version& next = versions[a.resource][a.version + 1];
            if (next.producer != kInvalidId && next.producer != p)
                fail(resourceLabel(desc, a.resource) + ": version " + std::to_string(a.version) +
                     " is written by both " + passLabel(desc, next.producer) + " and " + passLabel(desc, p) +
                     "; write the handle the first write returned");
            next.producer = p;
            const uint32_t mips = ws.index.mips[a.resource];
            std::vector<uint8_t>& overwritten = versions[a.resource][a.version].overwritten;
            overwritten.resize(mips, 0);
            for (uint32_t m = a.range.baseMip; m < std::min(mipEnd(a, mips), mips); ++m)
                overwritten[m] = 1;
        }
        checkPassConsistency(desc, ws, p);
    }

    // Content per mip, then the reads that find none.
    for (ResourceId r = 0; r < resourceCount; ++r) {
        const uint32_t mips = ws.index.mips[r];
        for (std::size_t v = 0; v < versions[r].size(); ++v) {
            Version& now = versions[r][v];
            now.content.assign(mips, kInvalidId);
            if (v == 0)
                continue;
            const Version& before = versions[r][v - 1];
            for (uint32_t m = 0; m < mips; ++m)
                now.content[m] =
                    m < before.overwritten.size() && before.overwritten[m] && now.producer != kInvalidId
                        ? now.producer
                        : before.content[m];
        }
    }
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            if (!needsContent(a))
                continue;
            const Version& version = versions[a.resource][a.version];
            if (a.version > 0 && version.producer == kInvalidId)
                fail(passLabel(desc, p) + " uses version " + std::to_string(a.version) + " of " +
                     resourceLabel(desc, a.resource) + ", which no pass writes");
            if (version.producer == p)
                fail(passLabel(desc, p) + " reads its own output: version " + std::to_string(a.version) +
                     " of " + resourceLabel(desc, a.resource) +
                     " is written by this same pass (read the handle it was given, or write all mips "
                     "through one handle)");
            if (!readsContent(a) || ws.facts[a.resource].initialContent)
                continue;
            const uint32_t mips = ws.index.mips[a.resource];
            for (uint32_t m = a.range.baseMip; m < std::min(mipEnd(a, mips), mips); ++m) {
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
        for (const Version& v : versions[o.resource])
            written |= v.producer != kInvalidId;
        if (!written)
            fail(resourceLabel(desc, o.resource) + " is marked as an output, but no pass writes it");
    }
    // validate()'s detectors and these checks test the same conditions; a graph that fails
    // one and passes the other is a compiler bug, reported as one rather than compiled.
    fail("internal error: validation rejected the graph but found no error to report");
}

} // namespace glint::graph::detail
