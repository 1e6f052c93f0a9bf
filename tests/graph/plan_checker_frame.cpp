// The walk through one compiled frame: initial states, every pass (barriers, then its
// accesses and attachment ops), final barriers, and what leaves the frame.
#include "plan_checker_state.h"

#include <algorithm>

namespace glint::testing::checker {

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

} // namespace glint::testing::checker
