// See plan_checker.h. Per subresource the checker keeps: what content it holds (which
// pass wrote it, the initial content, nothing, or garbage), its layout, and the
// operations since the last write (that write and the reads after it), each with the
// stages it is ordered before and the (stage, access) pairs its writes are visible to.
#include "plan_checker.h"

#include "plan_checker_model.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace glint::testing {
namespace {

using namespace graph;
using model::accessCovered;
using model::expandStages;

constexpr PassId kInitial = kInvalidId - 1; // content the resource arrived with
constexpr PassId kNothing = kInvalidId;     // never written
constexpr PassId kGarbage = kInvalidId - 2; // discarded (UNDEFINED layout, DONT_CARE)

struct Visibility {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
};

struct TrackedOp {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    bool write = false;
    VkPipelineStageFlags2 chain = 0; // later ops in these stages are ordered after it
    bool available = false;
    std::vector<Visibility> visible;
    std::string what;
};

struct Sub {
    PassId content = kNothing;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    std::vector<TrackedOp> ops; // writes and reads not yet superseded
};

std::string stageText(PassId p, const GraphDesc& d) {
    if (p == kInitial)
        return "the initial content";
    if (p == kNothing)
        return "nothing";
    if (p == kGarbage)
        return "discarded content";
    return "pass '" + d.passes[p].name + "'";
}

class Checker {
public:
    Checker(const GraphDesc& d, const CompiledGraph& c) : d_(d), c_(c) {}
    std::vector<std::string> run();

private:
    uint32_t mips(ResourceId r) const;
    bool initialContent(ResourceId r) const;
    PassId reference(ResourceId r, uint32_t version, uint32_t mip) const;
    void applyBatch(const BarrierBatch& batch, const std::string& where);
    void touch(ResourceId r, const std::string& where);
    void checkOp(Sub& s, const TrackedOp& op, const std::string& what);
    void problem(std::string text) { problems_.push_back(std::move(text)); }

    const GraphDesc& d_;
    const CompiledGraph& c_;
    std::vector<std::vector<Sub>> subs_;
    std::vector<bool> touched_, dead_;
    std::vector<std::string> problems_;
};

uint32_t Checker::mips(ResourceId r) const {
    const ResourceDecl& res = d_.resources[r];
    if (res.kind == ResourceKind::Buffer)
        return 1;
    const ResourceDecl& shape = res.historyOf != kInvalidId ? d_.resources[res.historyOf] : res;
    if (shape.imported)
        return shape.importedMips;
    uint32_t w = shape.texture.size.width, h = shape.texture.size.height;
    if (shape.texture.size.mode == TextureSize::Mode::OutputRelative) {
        w = std::max(1u, uint32_t(std::lround(double(d_.outputExtent.width) * shape.texture.size.scaleX)));
        h = std::max(1u, uint32_t(std::lround(double(d_.outputExtent.height) * shape.texture.size.scaleY)));
    }
    return shape.texture.mipLevels == kAllMips ? uint32_t(std::bit_width(std::max(w, h)))
                                               : shape.texture.mipLevels;
}

bool Checker::initialContent(ResourceId r) const {
    const ResourceDecl& res = d_.resources[r];
    return (res.imported && res.importedState.hasContent) || res.historyOf != kInvalidId;
}

// What the declarations say mip `mip` holds at `version`: the write of the highest
// earlier version that names that mip.
PassId Checker::reference(ResourceId r, uint32_t version, uint32_t mip) const {
    for (uint32_t v = version; v-- > 0;)
        for (PassId p = 0; p < d_.passes.size(); ++p)
            for (const AccessDecl& a : d_.passes[p].accesses)
                if (a.resource == r && a.version == v &&
                    model::describe(a.access, d_.passes[p].kind, ResourceKind::Texture).write) {
                    const uint32_t end =
                        a.range.mipCount == kAllMips ? mips(r) : a.range.baseMip + a.range.mipCount;
                    if (d_.resources[r].kind == ResourceKind::Buffer || (mip >= a.range.baseMip && mip < end))
                        return p;
                }
    return initialContent(r) ? kInitial : kNothing;
}

bool ordered(const TrackedOp& before, VkPipelineStageFlags2 stages) {
    return (expandStages(before.chain) & stages) == stages;
}

void Checker::checkOp(Sub& s, const TrackedOp& op, const std::string& what) {
    for (const TrackedOp& prior : s.ops) {
        if (!prior.write && !op.write)
            continue; // read after read: no hazard
        if (!ordered(prior, op.stages)) {
            problem(what + " is not ordered after " + prior.what);
            continue;
        }
        if (prior.write && !op.write) {
            bool seen = true;
            for (VkPipelineStageFlags2 bit = 1; bit; bit <<= 1)
                if (op.stages & bit)
                    seen &= std::any_of(prior.visible.begin(), prior.visible.end(), [&](const Visibility& v) {
                        return (expandStages(v.stages) & bit) && accessCovered(v.access, op.access);
                    });
            if (!seen)
                problem(what + " does not see " + prior.what + " (not made visible)");
        }
        if (prior.write && op.write && !prior.available)
            problem(what + " overwrites " + prior.what + " before it was made available");
    }
}

void Checker::touch(ResourceId r, const std::string& where) {
    if (dead_[r])
        problem(where + ": resource '" + d_.resources[r].name +
                "' is used after another resource took over its memory");
    if (touched_[r])
        return;
    touched_[r] = true;
    const ResourcePlan& pr = c_.resources[r];
    if (pr.memoryBlock == kInvalidId)
        return;
    // Taking over aliased memory: every earlier occupant's operations become prior
    // operations of this resource, which its first use (a transition) must wait for.
    for (ResourceId q = 0; q < d_.resources.size(); ++q) {
        const ResourcePlan& pq = c_.resources[q];
        if (q == r || !touched_[q] || pq.memoryBlock != pr.memoryBlock || dead_[q] ||
            pq.memoryOffset >= pr.memoryOffset + pr.memorySize ||
            pr.memoryOffset >= pq.memoryOffset + pq.memorySize)
            continue;
        dead_[q] = true;
        for (Sub& from : subs_[q])
            for (TrackedOp op : from.ops) {
                op.what = op.what + " (on '" + d_.resources[q].name + "', whose memory '" +
                          d_.resources[r].name + "' takes over)";
                for (Sub& to : subs_[r])
                    to.ops.push_back(op);
            }
    }
}

void Checker::applyBatch(const BarrierBatch& batch, const std::string& where) {
    struct Effect {
        TrackedOp* op;
        VkPipelineStageFlags2 chain;
        bool makeAvailable;
        Visibility visible;
    };
    std::vector<Effect> effects; // decided against the state before the batch
    auto inScope = [](const TrackedOp& op, VkPipelineStageFlags2 src) {
        const VkPipelineStageFlags2 s = expandStages(src);
        return (expandStages(op.chain) & s) || (op.stages && (op.stages & s) == op.stages);
    };
    auto barrierOn = [&](ResourceId r, uint32_t base, uint32_t count, VkPipelineStageFlags2 src,
                         VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dst, VkAccessFlags2 dstAccess) {
        // Execution dependency: global. Memory dependency: this resource's subresources.
        for (ResourceId x = 0; x < subs_.size(); ++x)
            for (uint32_t m = 0; m < subs_[x].size(); ++m)
                for (TrackedOp& op : subs_[x][m].ops) {
                    if (!inScope(op, src))
                        continue;
                    const bool mine = x == r && m >= base && m < base + count;
                    const bool avail =
                        mine && op.write &&
                        (op.available || accessCovered(srcAccess, model::writeBits(op.access)));
                    effects.push_back({&op, expandStages(dst), avail, {dst, dstAccess}});
                }
    };
    for (const ImageBarrier& b : batch.images) {
        touch(b.resource, where);
        barrierOn(b.resource, b.baseMip, b.mipCount, b.srcStage, b.srcAccess, b.dstStage, b.dstAccess);
    }
    for (const BufferBarrier& b : batch.buffers) {
        touch(b.resource, where);
        barrierOn(b.resource, 0, 1, b.srcStage, b.srcAccess, b.dstStage, b.dstAccess);
    }
    // Layout transitions: a write at the barrier that every prior operation must precede.
    for (const ImageBarrier& b : batch.images)
        for (uint32_t m = b.baseMip; m < b.baseMip + b.mipCount && m < subs_[b.resource].size(); ++m) {
            Sub& s = subs_[b.resource][m];
            if (b.oldLayout == b.newLayout)
                continue;
            const std::string what =
                where + ": transition of '" + d_.resources[b.resource].name + "' mip " + std::to_string(m);
            if (b.oldLayout != VK_IMAGE_LAYOUT_UNDEFINED && b.oldLayout != s.layout)
                problem(what + " claims old layout " + std::to_string(b.oldLayout) + " but it is in " +
                        std::to_string(s.layout));
            for (const TrackedOp& prior : s.ops) {
                if (!inScope(prior, b.srcStage))
                    problem(what + " is not ordered after " + prior.what);
                else if (prior.write && !prior.available &&
                         !accessCovered(b.srcAccess, model::writeBits(prior.access)))
                    problem(what + " does not wait for " + prior.what + " to be made available");
            }
        }
    for (const Effect& e : effects) {
        e.op->chain |= e.chain;
        if (e.makeAvailable)
            e.op->available = true;
        if (e.op->available && e.op->write)
            e.op->visible.push_back(e.visible);
    }
    for (const ImageBarrier& b : batch.images)
        for (uint32_t m = b.baseMip; m < b.baseMip + b.mipCount && m < subs_[b.resource].size(); ++m) {
            Sub& s = subs_[b.resource][m];
            if (b.oldLayout == b.newLayout)
                continue;
            if (b.oldLayout == VK_IMAGE_LAYOUT_UNDEFINED && s.content != kNothing)
                s.content = kGarbage;
            s.layout = b.newLayout;
            TrackedOp t{expandStages(b.dstStage),
                        0,
                        true,
                        expandStages(b.dstStage),
                        true,
                        {{b.dstStage, b.dstAccess}},
                        "the transition of '" + d_.resources[b.resource].name + "' mip " + std::to_string(m) +
                            " (" + where + ")"};
            s.ops.assign(1, t);
        }
}

std::vector<std::string> Checker::run() {
    const std::size_t n = d_.resources.size();
    subs_.resize(n);
    touched_.assign(n, false);
    dead_.assign(n, false);
    for (ResourceId r = 0; r < n; ++r) {
        const ResourceDecl& res = d_.resources[r];
        Sub init;
        init.content = initialContent(r) ? kInitial : kNothing;
        if (res.imported) {
            init.layout = res.importedState.initialLayout;
            const VkAccessFlags2 a = res.importedState.initialAccess;
            if (res.importedState.initialStage || a) {
                const bool write = accessCovered(VK_ACCESS_2_MEMORY_WRITE_BIT, a) && a != 0 &&
                                   !accessCovered(VK_ACCESS_2_MEMORY_READ_BIT, a);
                init.ops.push_back({expandStages(res.importedState.initialStage),
                                    a,
                                    write,
                                    0,
                                    false,
                                    {},
                                    "the work before the frame on '" + res.name + "'"});
            }
        } else if (res.historyOf != kInvalidId) {
            init.layout = d_.resources[res.historyOf].historyLayout;
        } else if (res.hasHistory) {
            init.ops.push_back({expandStages(VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT),
                                VK_ACCESS_2_MEMORY_READ_BIT,
                                false,
                                0,
                                false,
                                {},
                                "last frame's reads of '" + res.name + "'"});
        }
        subs_[r].assign(mips(r), init);
    }
    std::vector<uint32_t> runs(d_.passes.size(), 0);
    for (const PassPlan& pp : c_.passes)
        ++runs[pp.pass];
    for (PassId p = 0; p < d_.passes.size(); ++p) {
        bool root = d_.passes[p].sideEffect;
        for (const AccessDecl& a : d_.passes[p].accesses)
            root |= model::describe(a.access, d_.passes[p].kind, d_.resources[a.resource].kind).write &&
                    (d_.resources[a.resource].imported || d_.resources[a.resource].hasHistory);
        if (runs[p] > 1)
            problem("pass '" + d_.passes[p].name + "' runs " + std::to_string(runs[p]) + " times");
        if (root && runs[p] == 0)
            problem("pass '" + d_.passes[p].name + "' has effects outside the graph but was culled");
    }
    struct Pending {
        ResourceId r;
        uint32_t mip;
        TrackedOp op;
        PassId content; // kInvalidId: unchanged
    };
    std::vector<Pending> pending;
    for (const PassPlan& pp : c_.passes) {
        const PassDecl& pass = d_.passes[pp.pass];
        const std::string where = "pass '" + pass.name + "'";
        applyBatch(pp.barriers, where);
        pending.clear();
        for (const AccessDecl& a : pass.accesses) {
            touch(a.resource, where);
            const ResourceDecl& res = d_.resources[a.resource];
            const model::AccessModel am = model::describe(a.access, pass.kind, res.kind);
            const uint32_t end = res.kind == ResourceKind::Buffer ? 1
                                 : a.range.mipCount == kAllMips   ? mips(a.resource)
                                                                  : a.range.baseMip + a.range.mipCount;
            for (uint32_t m = res.kind == ResourceKind::Buffer ? 0 : a.range.baseMip; m < end; ++m) {
                Sub& s = subs_[a.resource][m];
                const std::string what = where + " " + std::to_string(int(a.access)) + "-access of '" +
                                         res.name + "' mip " + std::to_string(m);
                if (res.kind == ResourceKind::Texture && s.layout != am.layout)
                    problem(what + " runs in layout " + std::to_string(s.layout) + ", needs " +
                            std::to_string(am.layout));
                const AttachmentPlan* att = nullptr;
                for (const AttachmentPlan& x : pp.attachments)
                    if (x.resource == a.resource && x.mip == m)
                        att = &x;
                if (am.attachment && !att) {
                    problem(what + ": no attachment in the plan");
                    continue;
                }
                PassId seen = s.content;
                if (att && att->load != VK_ATTACHMENT_LOAD_OP_LOAD)
                    seen = kGarbage;
                if (model::needsEarlierContent(a, initialContent(a.resource))) {
                    const PassId expected = reference(a.resource, a.version, m);
                    if (seen != expected && !(expected == kNothing && seen == kGarbage))
                        problem(what + " should see " + stageText(expected, d_) + " but sees " +
                                stageText(seen, d_));
                }
                if (att && a.clear && att->load != VK_ATTACHMENT_LOAD_OP_CLEAR)
                    problem(what + ": a clear was asked for, the load op is " + std::to_string(att->load));
                const bool depth = a.access != Access::ColorAttachment;
                const VkPipelineStageFlags2 attStage = depth
                                                           ? VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT
                                                           : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
                const VkAccessFlags2 attRead = depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT
                                                     : VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
                const VkAccessFlags2 attWrite = depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT
                                                      : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
                std::vector<TrackedOp> ops;
                if (att && att->load == VK_ATTACHMENT_LOAD_OP_LOAD)
                    ops.push_back({attStage, attRead, false, 0, false, {}, what + " (load)"});
                else if (att)
                    ops.push_back(
                        {attStage, attWrite, true, 0, false, {}, what + " (load op clear/discard)"});
                ops.push_back({expandStages(am.op.stages), am.op.access, am.write, 0, false, {}, what});
                PassId content = am.write ? pp.pass : kInvalidId;
                if (att && am.write && att->store != VK_ATTACHMENT_STORE_OP_NONE) {
                    ops.push_back({depth ? VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT
                                         : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   attWrite,
                                   true,
                                   0,
                                   false,
                                   {},
                                   what + " (store)"});
                    if (att->store == VK_ATTACHMENT_STORE_OP_DONT_CARE)
                        content = kGarbage;
                }
                for (const TrackedOp& op : ops) {
                    checkOp(s, op, op.what);
                    pending.push_back({a.resource, m, op, kInvalidId});
                }
                pending.back().content = content;
            }
        }
        // Apply after checking: accesses of one pass are unordered among themselves.
        std::vector<std::pair<ResourceId, uint32_t>> written;
        for (const Pending& x : pending)
            if (x.op.write)
                written.emplace_back(x.r, x.mip);
        for (const auto& [r, m] : written)
            subs_[r][m].ops.clear();
        for (const Pending& x : pending) {
            Sub& s = subs_[x.r][x.mip];
            s.ops.push_back(x.op);
            if (x.content != kInvalidId)
                s.content = x.content;
        }
    }
    applyBatch(c_.finalBarriers, "final barriers");
    // What leaves the graph: imports, history, outputs.
    std::vector<uint32_t> lastVersion(n, 0);
    std::vector<bool> written(n, false);
    for (const PassPlan& pp : c_.passes)
        for (const AccessDecl& a : d_.passes[pp.pass].accesses)
            if (model::describe(a.access, d_.passes[pp.pass].kind, d_.resources[a.resource].kind).write) {
                lastVersion[a.resource] = std::max(lastVersion[a.resource], a.version + 1);
                written[a.resource] = true;
            }
    for (ResourceId r = 0; r < n; ++r) {
        const ResourceDecl& res = d_.resources[r];
        const bool output = std::any_of(d_.outputs.begin(), d_.outputs.end(),
                                        [&](const OutputDecl& o) { return o.resource == r; });
        const bool leaves = res.imported || res.hasHistory || output;
        if (leaves && written[r])
            for (uint32_t m = 0; m < subs_[r].size(); ++m) {
                const PassId expected = reference(r, lastVersion[r], m);
                const PassId actual = subs_[r][m].content;
                if (actual != expected && !(expected == kNothing && actual == kGarbage))
                    problem("'" + res.name + "' mip " + std::to_string(m) + " leaves the frame holding " +
                            stageText(actual, d_) + " instead of " + stageText(expected, d_));
            }
        VkImageLayout finalLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        TrackedOp after{0, 0, false, 0, false, {}, "the use after the frame of '" + res.name + "'"};
        if (res.imported) {
            finalLayout = res.importedState.finalLayout;
            after.stages = expandStages(res.importedState.finalStage);
            after.access = res.importedState.finalAccess;
        } else if ((res.hasHistory || res.historyOf != kInvalidId) && c_.resources[r].used) {
            finalLayout = (res.hasHistory ? res : d_.resources[res.historyOf]).historyLayout;
            after.stages = expandStages(VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
            after.access = VK_ACCESS_2_MEMORY_READ_BIT;
        } else {
            continue;
        }
        for (uint32_t m = 0; m < subs_[r].size(); ++m) {
            if (res.kind == ResourceKind::Texture && finalLayout != VK_IMAGE_LAYOUT_UNDEFINED &&
                subs_[r][m].layout != finalLayout)
                problem("'" + res.name + "' mip " + std::to_string(m) + " ends in layout " +
                        std::to_string(subs_[r][m].layout) + ", declared final layout " +
                        std::to_string(finalLayout));
            if (c_.resources[r].used) // work before the frame on an unused import is not the graph's
                checkOp(subs_[r][m], after, after.what + " mip " + std::to_string(m));
        }
    }
    return problems_;
}

} // namespace

std::vector<std::string> checkPlan(const GraphDesc& desc, const CompiledGraph& plan) {
    return Checker(desc, plan).run();
}

} // namespace glint::testing
