#include "graph/graph_export.h"

#include "core/error.h"
#include "graph/detail/access_info.h"
#include "graph/detail/vk_names.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace glint::graph {
namespace {

const char* kindName(PassKind kind) {
    switch (kind) {
    case PassKind::Graphics:
        return "graphics";
    case PassKind::Compute:
        return "compute";
    default:
        return "transfer";
    }
}

std::string mipText(uint32_t base, uint32_t count) {
    return count == 1 ? "mip " + std::to_string(base)
                      : "mips " + std::to_string(base) + "-" + std::to_string(base + count - 1);
}

std::string barrierText(const GraphDesc& desc, const ImageBarrier& b) {
    return desc.resources[b.resource].name + " " + mipText(b.baseMip, b.mipCount) + ": " +
           layoutName(b.oldLayout) + " -> " + layoutName(b.newLayout) + " | " + stageNames(b.srcStage) +
           " / " + accessNames(b.srcAccess) + " -> " + stageNames(b.dstStage) + " / " +
           accessNames(b.dstAccess);
}

std::string barrierText(const GraphDesc& desc, const BufferBarrier& b) {
    return desc.resources[b.resource].name + ": " + stageNames(b.srcStage) + " / " +
           accessNames(b.srcAccess) + " -> " + stageNames(b.dstStage) + " / " + accessNames(b.dstAccess);
}

std::string dotEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out;
}

nlohmann::json barrierJson(const GraphDesc& desc, const ImageBarrier& b) {
    return {{"resource", desc.resources[b.resource].name},
            {"baseMip", b.baseMip},
            {"mipCount", b.mipCount},
            {"oldLayout", layoutName(b.oldLayout)},
            {"newLayout", layoutName(b.newLayout)},
            {"srcStage", stageNames(b.srcStage)},
            {"srcAccess", accessNames(b.srcAccess)},
            {"dstStage", stageNames(b.dstStage)},
            {"dstAccess", accessNames(b.dstAccess)}};
}

nlohmann::json bufferBarrierJson(const GraphDesc& desc, const BufferBarrier& b) {
    return {{"resource", desc.resources[b.resource].name},
            {"srcStage", stageNames(b.srcStage)},
            {"srcAccess", accessNames(b.srcAccess)},
            {"dstStage", stageNames(b.dstStage)},
            {"dstAccess", accessNames(b.dstAccess)}};
}

} // namespace

std::string planText(const GraphDesc& desc, const CompiledGraph& graph) {
    std::ostringstream out;
    for (const PassPlan& plan : graph.passes) {
        out << "pass " << desc.passes[plan.pass].name << "\n";
        for (const ImageBarrier& b : plan.barriers.images)
            out << "  barrier " << barrierText(desc, b) << "\n";
        for (const BufferBarrier& b : plan.barriers.buffers)
            out << "  barrier " << barrierText(desc, b) << "\n";
        for (const AttachmentPlan& a : plan.attachments)
            out << "  attachment " << desc.resources[a.resource].name << " " << layoutName(a.layout) << " "
                << loadOpName(a.load) << "/" << storeOpName(a.store) << "\n";
    }
    if (!graph.finalBarriers.empty()) {
        out << "final\n";
        for (const ImageBarrier& b : graph.finalBarriers.images)
            out << "  barrier " << barrierText(desc, b) << "\n";
        for (const BufferBarrier& b : graph.finalBarriers.buffers)
            out << "  barrier " << barrierText(desc, b) << "\n";
    }
    for (PassId p = 0; p < desc.passes.size(); ++p)
        if (graph.culled[p])
            out << "culled " << desc.passes[p].name << "\n";
    return out.str();
}

std::string exportDot(const GraphDesc& desc, const CompiledGraph& graph) {
    std::ostringstream out;
    out << "digraph glint {\n  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        const PassDecl& pass = desc.passes[p];
        const uint32_t order = graph.orderOf(p);
        std::string label = dotEscape(pass.name) + "\\n" + kindName(pass.kind);
        if (graph.culled[p]) {
            label += " (culled)";
            out << "  p" << p << " [shape=box, style=dashed, color=gray, fontcolor=gray, label=\"" << label
                << "\"];\n";
            continue;
        }
        const PassPlan& plan = graph.passes[order];
        label += " #" + std::to_string(order);
        for (const ImageBarrier& b : plan.barriers.images)
            label += "\\l" + dotEscape(barrierText(desc, b));
        for (const BufferBarrier& b : plan.barriers.buffers)
            label += "\\l" + dotEscape(barrierText(desc, b));
        out << "  p" << p << " [shape=box, style=filled, fillcolor=\"#dde8ff\", label=\"" << label
            << "\\l\"];\n";
    }
    std::set<std::pair<ResourceId, uint32_t>> versions;
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            versions.insert({a.resource, a.version});
            if (isWrite(a.access))
                versions.insert({a.resource, a.version + 1});
        }
    for (const auto& [r, v] : versions) {
        const ResourceDecl& res = desc.resources[r];
        const ResourcePlan& plan = graph.resources[r];
        std::string label = dotEscape(res.name) + " v" + std::to_string(v);
        if (res.imported)
            label += "\\nimported";
        else if (plan.memoryBlock != kInvalidId)
            label +=
                "\\nblock " + std::to_string(plan.memoryBlock) + " @" + std::to_string(plan.memoryOffset);
        out << "  r" << r << "_" << v << " [shape=ellipse, " << (res.imported ? "style=bold, " : "")
            << "label=\"" << label << "\"];\n";
    }
    for (PassId p = 0; p < desc.passes.size(); ++p)
        for (const AccessDecl& a : desc.passes[p].accesses) {
            const std::string style = graph.culled[p] ? ", style=dashed, color=gray" : "";
            out << "  r" << a.resource << "_" << a.version << " -> p" << p << " [label=\""
                << accessName(a.access) << "\"" << style << "];\n";
            if (isWrite(a.access))
                out << "  p" << p << " -> r" << a.resource << "_" << a.version + 1 << " [color=\"#c03030\""
                    << style << "];\n";
        }
    out << "  memory [shape=note, label=\"memory plan (aliasing " << (graph.memory.aliasing ? "on" : "off")
        << ")\\l" << graph.memory.bytesWithAliasing << " bytes with aliasing\\l"
        << graph.memory.bytesWithoutAliasing << " bytes without\\l";
    for (std::size_t b = 0; b < graph.memory.blocks.size(); ++b)
        out << "block " << b << ": " << graph.memory.blocks[b].size << " bytes, "
            << graph.memory.blocks[b].residents.size() << " resources\\l";
    out << "\"];\n}\n";
    return out.str();
}

std::string exportJson(const GraphDesc& desc, const CompiledGraph& graph) {
    nlohmann::json root;
    root["outputExtent"] = {desc.outputExtent.width, desc.outputExtent.height};
    for (PassId p = 0; p < desc.passes.size(); ++p) {
        const PassDecl& pass = desc.passes[p];
        nlohmann::json j{{"name", pass.name},
                         {"kind", kindName(pass.kind)},
                         {"culled", bool(graph.culled[p])},
                         {"sideEffect", pass.sideEffect}};
        for (const AccessDecl& a : pass.accesses)
            j["accesses"].push_back(
                {{"resource", desc.resources[a.resource].name},
                 {"version", a.version},
                 {"access", accessName(a.access)},
                 {"baseMip", a.range.baseMip},
                 {"mipCount", a.range.mipCount == kAllMips ? -1 : int64_t(a.range.mipCount)}});
        const uint32_t order = graph.orderOf(p);
        if (order != kInvalidId) {
            const PassPlan& plan = graph.passes[order];
            j["order"] = order;
            j["barriers"] = nlohmann::json::array();
            for (const ImageBarrier& b : plan.barriers.images)
                j["barriers"].push_back(barrierJson(desc, b));
            for (const BufferBarrier& b : plan.barriers.buffers)
                j["barriers"].push_back(bufferBarrierJson(desc, b));
            for (const AttachmentPlan& a : plan.attachments)
                j["attachments"].push_back({{"resource", desc.resources[a.resource].name},
                                            {"layout", layoutName(a.layout)},
                                            {"load", loadOpName(a.load)},
                                            {"store", storeOpName(a.store)}});
        }
        root["passes"].push_back(j);
    }
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        const ResourceDecl& res = desc.resources[r];
        const ResourcePlan& plan = graph.resources[r];
        nlohmann::json j{{"name", res.name},
                         {"kind", res.kind == ResourceKind::Texture ? "texture" : "buffer"},
                         {"imported", res.imported},
                         {"used", plan.used},
                         {"aliasable", plan.aliasable}};
        if (res.kind == ResourceKind::Texture) {
            j["format"] = static_cast<int>(res.texture.format);
            j["extent"] = {plan.extent.width, plan.extent.height};
            j["mipLevels"] = plan.mipLevels;
            j["usage"] = plan.imageUsage;
        } else {
            j["size"] = res.buffer.size;
            j["usage"] = plan.bufferUsage;
        }
        if (plan.used) {
            j["firstUse"] = plan.firstUse;
            j["lastUse"] = plan.lastUse;
        }
        if (plan.memoryBlock != kInvalidId)
            j["memory"] = {
                {"block", plan.memoryBlock}, {"offset", plan.memoryOffset}, {"size", plan.memorySize}};
        root["resources"].push_back(j);
    }
    root["finalBarriers"] = nlohmann::json::array();
    for (const ImageBarrier& b : graph.finalBarriers.images)
        root["finalBarriers"].push_back(barrierJson(desc, b));
    for (const BufferBarrier& b : graph.finalBarriers.buffers)
        root["finalBarriers"].push_back(bufferBarrierJson(desc, b));
    nlohmann::json memory{{"aliasing", graph.memory.aliasing},
                          {"bytesWithAliasing", graph.memory.bytesWithAliasing},
                          {"bytesWithoutAliasing", graph.memory.bytesWithoutAliasing},
                          {"blocks", nlohmann::json::array()}};
    for (const MemoryBlockPlan& b : graph.memory.blocks) {
        nlohmann::json residents = nlohmann::json::array();
        for (ResourceId r : b.residents)
            residents.push_back(desc.resources[r].name);
        memory["blocks"].push_back(
            {{"size", b.size}, {"memoryTypeBits", b.memoryTypeBits}, {"residents", residents}});
    }
    root["memory"] = memory;
    return root.dump(2) + "\n";
}

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary);
    if (!file)
        throw Error("cannot open '" + path + "' for writing");
    file << text;
    if (!file)
        throw Error("cannot write '" + path + "'");
}

} // namespace glint::graph
