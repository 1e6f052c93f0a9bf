// Phase 1: validate. Builds the version index and rejects graphs that cannot run, with
// messages that name the pass and the resource.
#include "gpu/format.h"
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"

#include <algorithm>
#include <map>

namespace glint::graph::detail {

std::string passLabel(const GraphDesc& desc, PassId pass) {
    return "pass '" + desc.passes[pass].name + "'";
}

std::string resourceLabel(const GraphDesc& desc, ResourceId resource) {
    return "resource '" + desc.resources[resource].name + "'";
}

namespace {

[[noreturn]] void fail(const std::string& message) {
    throw GraphError("render graph: " + message);
}

const gpu::FormatInfo* knownFormat(VkFormat format) {
    try {
        return &gpu::formatInfo(format);
    } catch (const Error&) {
        return nullptr;
    }
}

void checkAccessAgainstFormat(const GraphDesc& desc, const Workspace& ws, PassId p, const AccessDecl& a) {
    const GraphIndex& index = ws.index;
    const ResourceKind kind = ws.facts[a.resource].kind;
    // Messages are built only on failure: this runs for every access of every frame.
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
    const uint32_t mips = index.mips[a.resource];
    if (a.range.baseMip >= mips ||
        (a.range.mipCount != kAllMips && a.range.baseMip + a.range.mipCount > mips))
        fail(where() + ": mip range starting at " + std::to_string(a.range.baseMip) + " exceeds its " +
             std::to_string(mips) + " mip level(s)");
    if (isAttachment(a.access) && a.range.mipCount != 1 && mips > 1)
        fail(where() + ": an attachment must name exactly one mip");
}

// Same subresource in two layouts within one pass is impossible to satisfy. Only accesses
// to one resource can clash, so an access is compared with the earlier accesses of the pass
// to its resource, mip by mip, and with nothing when there are none (the common case).
void checkPassConsistency(const GraphDesc& desc, const Workspace& ws, PassId p) {
    const PassDecl& pass = desc.passes[p];
    const GraphIndex& index = ws.index;
    const std::vector<AccessDecl>& accesses = pass.accesses;
    std::optional<std::pair<Extent, ResourceId>> attachmentExtent;
    for (std::size_t i = 0; i < accesses.size(); ++i) {
        const AccessDecl& a = accesses[i];
        if (ws.facts[a.resource].kind != ResourceKind::Texture)
            continue;
        std::size_t firstSame = 0;
        while (firstSame < i && accesses[firstSame].resource != a.resource)
            ++firstSame;
        if (firstSame < i) {
            const VkImageLayout layout = accessInfo(a.access, pass.kind, ResourceKind::Texture).layout;
            const uint32_t mips = index.mips[a.resource];
            for (uint32_t m = a.range.baseMip; m < mipEnd(a, mips); ++m) {
                // The earliest access naming this mip: every later one either matched its
                // layout or failed here already.
                for (std::size_t j = firstSame; j < i; ++j) {
                    const AccessDecl& b = accesses[j];
                    if (b.resource != a.resource || m < b.range.baseMip || m >= mipEnd(b, mips))
                        continue;
                    if (accessInfo(b.access, pass.kind, ResourceKind::Texture).layout != layout)
                        fail(passLabel(desc, p) + " uses mip " + std::to_string(m) + " of " +
                             resourceLabel(desc, a.resource) + " as both " + accessName(b.access) + " and " +
                             accessName(a.access) + ", which need different image layouts");
                    break;
                }
            }
        }
        if (isAttachment(a.access)) {
            const Extent base = index.extents[a.resource];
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

std::string describeCycle(const GraphDesc& desc, const std::vector<std::vector<PassId>>& edges,
                          const std::vector<uint8_t>& remaining) {
    // After Kahn's algorithm every remaining pass still has a remaining predecessor (else
    // its in-degree would have reached 0), but it may have no remaining successor (a pass
    // downstream of a cycle). So walk predecessors: the walk must close a real cycle.
    std::vector<PassId> predecessor(desc.passes.size(), kInvalidId);
    for (PassId from = 0; from < edges.size(); ++from)
        if (remaining[from])
            for (PassId to : edges[from])
                if (remaining[to] && predecessor[to] == kInvalidId)
                    predecessor[to] = from;
    PassId node = 0;
    while (!remaining[node])
        ++node;
    std::vector<int> seenAt(desc.passes.size(), -1);
    std::vector<PassId> path;
    while (seenAt[node] < 0) {
        seenAt[node] = static_cast<int>(path.size());
        path.push_back(node);
        node = predecessor[node];
    }
    // path[seenAt[node]..] walks the cycle backwards; print it in execution direction.
    std::vector<PassId> cycle(path.begin() + seenAt[node], path.end());
    std::reverse(cycle.begin(), cycle.end());
    // Start at the first declared pass of the cycle, so the message is stable.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string text;
    for (PassId p : cycle)
        text += "'" + desc.passes[p].name + "' -> ";
    return text + "'" + desc.passes[cycle.front()].name + "'";
}

} // namespace

void validate(const GraphDesc& desc, Workspace& ws) {
    if (desc.outputExtent.width == 0 || desc.outputExtent.height == 0)
        fail("output extent is 0x0");
    GraphIndex& index = ws.index;
    const std::size_t resourceCount = desc.resources.size();
    index.extents.assign(resourceCount, Extent{});
    index.mips.assign(resourceCount, 1);
    ws.facts.assign(resourceCount, ResourceFacts{});
    ws.formats.assign(resourceCount, nullptr);
    for (ResourceId r = 0; r < resourceCount; ++r) {
        const ResourceDecl& res = desc.resources[r];
        if (res.kind == ResourceKind::Texture) {
            // A history pair swaps its two images every frame, so both take the shape of `current`.
            const ResourceDecl& shape = res.historyOf < resourceCount ? desc.resources[res.historyOf] : res;
            index.extents[r] = textureExtent(desc, shape);
            index.mips[r] = textureMips(shape, index.extents[r]);
            ws.formats[r] = knownFormat(res.texture.format);
        }
        if (res.historyOf != kInvalidId &&
            (res.historyOf >= resourceCount || desc.resources[res.historyOf].kind != ResourceKind::Texture))
            fail(resourceLabel(desc, r) + ": history of an unknown or non-texture resource");
        if (res.kind == ResourceKind::Buffer && res.buffer.size == 0 && !res.imported)
            fail(resourceLabel(desc, r) + ": buffer of size 0");
        if (res.kind == ResourceKind::Texture && !res.imported) {
            const Extent e = index.extents[r];
            if (e.width == 0 || e.height == 0)
                fail(resourceLabel(desc, r) + ": texture extent is 0");
        }
        ws.facts[r] = {
            res.kind, res.imported, res.hasHistory, res.historyOf != kInvalidId, hasInitialContent(res),
            false};
    }
    checkDeclarations(desc, ws);
    for (const OutputDecl& o : desc.outputs) {
        if (o.resource >= resourceCount)
            fail("output names an unknown resource id " + std::to_string(o.resource));
        ws.facts[o.resource].output = true;
    }

    // Versions count the writes before them, and each version past 0 needs a write of the
    // one before, so none can exceed the number of accesses; a larger one (a hand-built
    // desc, 0xFFFFFFFF) would size the version table by it, or wrap version + 1 to 0.
    std::size_t accessCount = 0;
    for (const PassDecl& pass : desc.passes)
        accessCount += pass.accesses.size();
    // Each resource's version table sized once, before it is filled: the sizes repeat from
    // frame to frame, so the rows (and their readers, writers, content) keep their storage.
    ws.versionCount.assign(resourceCount, 0);
    for (const PassDecl& pass : desc.passes)
        for (const AccessDecl& a : pass.accesses)
            if (a.resource < resourceCount && a.version <= accessCount)
                ws.versionCount[a.resource] =
                    std::max<uint32_t>(ws.versionCount[a.resource], a.version + (isWrite(a.access) ? 2 : 1));
    if (index.versions.size() > resourceCount)
        index.versions.resize(resourceCount);
    index.versions.resize(resourceCount);
    for (ResourceId r = 0; r < resourceCount; ++r) {
        auto& versions = index.versions[r];
        if (versions.size() > ws.versionCount[r])
            versions.resize(ws.versionCount[r]);
        for (VersionUse& v : versions)
            v.reset();
        versions.resize(ws.versionCount[r]);
    }
    auto use = [&](ResourceId r, uint32_t version) -> VersionUse& { return index.versions[r][version]; };
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        const PassDecl& pass = desc.passes[p];
        for (const AccessDecl& a : pass.accesses) {
            if (a.resource >= resourceCount)
                fail(passLabel(desc, p) + " accesses an unknown resource id " + std::to_string(a.resource));
            if (a.version > accessCount)
                fail(passLabel(desc, p) + " " + accessName(a.access) + " of " +
                     resourceLabel(desc, a.resource) + ": version " + std::to_string(a.version) +
                     " cannot exist (the graph has " + std::to_string(accessCount) +
                     " access(es), so no chain of writes reaches it)");
            checkAccessAgainstFormat(desc, ws, p, a);
            if (isWrite(a.access)) {
                VersionUse& next = use(a.resource, a.version + 1);
                if (next.producer != kInvalidId && next.producer != p)
                    fail(resourceLabel(desc, a.resource) + ": version " + std::to_string(a.version) +
                         " is written by both " + passLabel(desc, next.producer) + " and " +
                         passLabel(desc, p) + "; write the handle the first write returned");
                next.producer = p;
                VersionUse& overwritten = use(a.resource, a.version);
                // Passes come in order, so a pass already listed is the last one: O(1), not a
                // scan (one producer may have 100,000 readers).
                if (overwritten.overwriters.empty() || overwritten.overwriters.back() != p)
                    overwritten.overwriters.push_back(p);
                const uint32_t mips = index.mips[a.resource];
                overwritten.overwritten.resize(mips, 0);
                for (uint32_t m = a.range.baseMip; m < mipEnd(a, mips); ++m)
                    overwritten.overwritten[m] = 1;
            }
            if (needsContent(a)) {
                auto& readers = use(a.resource, a.version).readers;
                if (readers.empty() || readers.back() != p)
                    readers.push_back(p);
            }
        }
        checkPassConsistency(desc, ws, p);
    }
    trackContent(desc, ws.facts, index);
    // Cycles. Versioned handles do not prevent them: a pass that reads an old version of
    // one resource while its producer reads what that pass writes closes a loop.
    const std::size_t passCount = desc.passes.size();
    dependencyEdges(desc, index, ws, index.edges);
    const auto& edges = index.edges;
    ws.indegree.assign(passCount, 0);
    for (const auto& out : edges)
        for (PassId to : out)
            ++ws.indegree[to];
    ws.ready.clear();
    for (PassId p = 0; p < passCount; ++p)
        if (ws.indegree[p] == 0)
            ws.ready.push_back(p);
    ws.remaining.assign(passCount, 1);
    std::size_t done = 0;
    while (!ws.ready.empty()) {
        const PassId p = ws.ready.back();
        ws.ready.pop_back();
        ws.remaining[p] = 0;
        ++done;
        for (PassId to : edges[p])
            if (--ws.indegree[to] == 0)
                ws.ready.push_back(to);
    }
    if (done != passCount)
        fail("cycle detected: " + describeCycle(desc, edges, ws.remaining));
}

GraphIndex validate(const GraphDesc& desc) {
    Workspace ws;
    validate(desc, ws);
    return std::move(ws.index);
}

} // namespace glint::graph::detail
