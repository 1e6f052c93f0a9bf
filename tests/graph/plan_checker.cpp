// See plan_checker.h. Per subresource the checker keeps: what content it holds (which
// pass wrote it, the initial content, nothing, or garbage), its layout, and the
// operations since the last write (that write and the reads after it), each with the
// stages it is ordered before and the (stage, access) pairs its writes are visible to.
#include "plan_checker_state.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace glint::testing::checker {

std::string stageText(PassId p, const GraphDesc& d) {
    if (p == kInitial)
        return "the initial content";
    if (p == kNothing)
        return "nothing";
    if (p == kGarbage)
        return "discarded content";
    return "pass '" + d.passes[p].name + "'";
}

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

} // namespace glint::testing::checker

namespace glint::testing {

std::vector<std::string> checkPlan(const graph::GraphDesc& desc, const graph::CompiledGraph& plan) {
    return checker::Checker(desc, plan).run();
}

} // namespace glint::testing
