// Phase 6: memory plan. Transient resources whose lifetimes do not overlap share memory.
// Resources are visited in order of first use; each takes the smallest free slot (a
// range of a block whose last occupant is done) that fits it, growing the slot at the
// end of the block if that one is free, else a new slot is appended. O(n log n), so a
// thousand-pass graph plans in microseconds.
//
// Who must be waited for is tracked by byte range, not by slot: a slot can be larger than
// its occupant (a smaller resource took a bigger free slot, or a merged run outgrew it), so
// the slot's last occupant does not cover all of it, and bytes beyond it were last used by
// older residents. Each block keeps, for every byte range ever occupied, the resource that
// used it last; a new resident waits, in its first barriers, for every one of them that its
// range overlaps, and then becomes the last user of its range.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"
#include "graph/detail/declaration_checks.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace glint::graph::detail {
namespace {

// Makes `r` the last user of [begin, end) and appends to `waitFor` every earlier resident
// of any byte of it. O(log n + ranges overlapped + the ranges after it, moved in place).
void occupy(BlockState& block, VkDeviceSize begin, VkDeviceSize end, ResourceId r,
            std::vector<ResourceId>& waitFor) {
    auto& users = block.lastUsers;
    auto first = std::lower_bound(users.begin(), users.end(), begin,
                                  [](const LastUser& u, VkDeviceSize at) { return u.begin < at; });
    if (first != users.begin() && std::prev(first)->end > begin)
        --first;
    auto last = first;
    while (last != users.end() && last->begin < end)
        waitFor.push_back((last++)->resource);
    // The overlapped ranges become: the part before the new range, the new range, the part after.
    LastUser pieces[3];
    std::size_t count = 0;
    if (first != last && first->begin < begin)
        pieces[count++] = {first->begin, begin, first->resource};
    pieces[count++] = {begin, end, r};
    if (first != last && std::prev(last)->end > end)
        pieces[count++] = {end, std::prev(last)->end, std::prev(last)->resource};
    const auto at = static_cast<std::size_t>(first - users.begin());
    const auto replaced = static_cast<std::size_t>(last - first);
    if (count > replaced)
        users.insert(users.begin() + static_cast<std::ptrdiff_t>(at), count - replaced, LastUser{});
    else
        users.erase(users.begin() + static_cast<std::ptrdiff_t>(at + count),
                    users.begin() + static_cast<std::ptrdiff_t>(at + replaced));
    std::copy(pieces, pieces + count, users.begin() + static_cast<std::ptrdiff_t>(at));
    std::sort(waitFor.begin(), waitFor.end());
    waitFor.erase(std::unique(waitFor.begin(), waitFor.end()), waitFor.end());
}

void releaseSlot(BlockState& block, uint32_t slot) {
    block.slots[slot].free = true;
    const std::pair<VkDeviceSize, uint32_t> entry{block.slots[slot].size, slot};
    block.freeBySize.insert(std::lower_bound(block.freeBySize.begin(), block.freeBySize.end(), entry), entry);
}

void forgetFree(BlockState& block, uint32_t slot) {
    const std::pair<VkDeviceSize, uint32_t> entry{block.slots[slot].size, slot};
    auto it = std::lower_bound(block.freeBySize.begin(), block.freeBySize.end(), entry);
    if (it != block.freeBySize.end() && *it == entry)
        block.freeBySize.erase(it);
    block.slots[slot].free = false;
}

// When no single free slot fits: the smallest run of neighbouring free slots that does
// (the last run may grow past the block's end), merged into one slot. kInvalidId when there
// is none.
uint32_t takeMergedRun(BlockState& block, const MemoryRequirements& req) {
    const auto count = static_cast<uint32_t>(block.slots.size());
    uint32_t bestFirst = kInvalidId, bestLast = 0;
    VkDeviceSize bestSize = ~VkDeviceSize(0);
    for (uint32_t first = 0; first < count; ++first) {
        const Slot& start = block.slots[first];
        if (!start.free || start.merged || start.offset % req.alignment != 0)
            continue;
        for (uint32_t last = first; last < count; ++last) {
            const Slot& s = block.slots[last];
            if (s.merged)
                continue;
            if (!s.free)
                break;
            const bool atEnd = s.offset + s.size >= block.end;

            const VkDeviceSize span = s.offset + s.size - start.offset;
            if (span >= req.size || atEnd) {
                const VkDeviceSize size = std::max(span, req.size);
                if (size < bestSize) {
                    bestSize = size;
                    bestFirst = first;
                    bestLast = last;
                }
                break;
            }
        }
    }
    if (bestFirst == kInvalidId)
        return kInvalidId;
    Slot& merged = block.slots[bestFirst];
    for (uint32_t i = bestFirst; i <= bestLast; ++i) {
        Slot& s = block.slots[i];
        if (s.merged)
            continue;
        forgetFree(block, i);
        if (i != bestFirst)
            s.merged = true;
    }
    merged.size = bestSize;
    block.end = std::max(block.end, merged.offset + merged.size);
    return bestFirst;
}

} // namespace

// Overflow-checked sums whose message (naming the resource) is built only on failure:
// this runs for every transient resource of every frame.
VkDeviceSize addOrFail(VkDeviceSize a, VkDeviceSize b, const GraphDesc& desc, ResourceId r) {
    if (b > std::numeric_limits<VkDeviceSize>::max() - a)
        return checkedAdd(a, b, resourceLabel(desc, r) + " memory"); // throws with the message
    return a + b;
}

VkDeviceSize alignOrFail(VkDeviceSize value, VkDeviceSize alignment, const GraphDesc& desc, ResourceId r) {
    if (alignment <= 1)
        return value;
    return addOrFail(value, alignment - 1, desc, r) / alignment * alignment;
}

void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                Workspace& ws, CompiledGraph& graph) {
    MemoryPlan& memory = graph.memory;
    memory.aliasing = options.aliasing;
    memory.bytesWithAliasing = 0;
    memory.bytesWithoutAliasing = 0;
    std::vector<ResourceId>& transient = ws.transient;
    transient.clear();
    std::vector<MemoryRequirements>& reqs = ws.reqs;
    reqs.assign(desc.resources.size(), MemoryRequirements{});
    for (ResourceId r = 0; r < desc.resources.size(); ++r) {
        ResourcePlan& plan = graph.resources[r];
        if (!plan.used || !plan.aliasable)
            continue;
        reqs[r] = requirements(r, desc.resources[r], plan);
        reqs[r].alignment = std::max<VkDeviceSize>(1, reqs[r].alignment);
        // Bounded so that offsets, ends and merged spans below stay far from wrapping.
        constexpr VkDeviceSize kMaxBytes = VkDeviceSize(1) << 56;
        if (reqs[r].size > kMaxBytes || reqs[r].alignment > kMaxBytes)
            throw GraphError("render graph: " + resourceLabel(desc, r) + " needs " +
                             std::to_string(reqs[r].size) + " bytes aligned to " +
                             std::to_string(reqs[r].alignment) + ", more than any memory plan can place");
        plan.memorySize = reqs[r].size;
        memory.bytesWithoutAliasing = addOrFail(memory.bytesWithoutAliasing, reqs[r].size, desc, r);
        transient.push_back(r);
    }
    // By first use, ties in declaration order (`transient` is in it): std::sort on the pair,
    // since std::stable_sort allocates a buffer on every call.
    std::sort(transient.begin(), transient.end(), [&](ResourceId a, ResourceId b) {
        const uint32_t fa = graph.resources[a].firstUse, fb = graph.resources[b].firstUse;
        return fa != fb ? fa < fb : a < b;
    });

    // Blocks (and the plan's blocks) are reused in place: `blockCount` of them are live.
    std::vector<BlockState>& blocks = ws.blocks;
    uint32_t blockCount = 0;
    // Occupied slots by the pass index after which they become free: a min-heap.
    auto& busy = ws.busy;
    busy.clear();
    const std::greater<> later;

    for (ResourceId r : transient) {
        ResourcePlan& plan = graph.resources[r];
        const MemoryRequirements& req = reqs[r];
        while (!busy.empty() && busy.front().first < plan.firstUse) {
            const auto [block, slot] = busy.front().second;
            std::pop_heap(busy.begin(), busy.end(), later);
            busy.pop_back();
            releaseSlot(blocks[block], slot);
        }
        uint32_t blockIndex = kInvalidId;
        if (options.aliasing) // one block per memory type; a graph uses a handful
            for (uint32_t b = 0; b < blockCount; ++b)
                if (blocks[b].typeBits == req.memoryTypeBits) {
                    blockIndex = b;
                    break;
                }
        if (blockIndex == kInvalidId) {
            blockIndex = blockCount++;
            if (blocks.size() < blockCount)
                blocks.emplace_back();
            blocks[blockIndex].reset(req.memoryTypeBits);
            if (memory.blocks.size() < blockCount)
                memory.blocks.emplace_back();
            MemoryBlockPlan& planned = memory.blocks[blockIndex];
            planned.size = 0;
            planned.memoryTypeBits = req.memoryTypeBits;
            planned.residents.clear();
        }
        BlockState& block = blocks[blockIndex];
        uint32_t slotIndex = kInvalidId;
        for (auto it = std::lower_bound(block.freeBySize.begin(), block.freeBySize.end(),
                                        std::pair<VkDeviceSize, uint32_t>{req.size, 0});
             it != block.freeBySize.end(); ++it)
            if (block.slots[it->second].offset % req.alignment == 0) {
                slotIndex = it->second;
                block.freeBySize.erase(it);
                block.slots[slotIndex].free = false;
                break;
            }
        if (slotIndex == kInvalidId)
            slotIndex = takeMergedRun(block, req);
        if (slotIndex == kInvalidId) {
            const VkDeviceSize offset = alignOrFail(block.end, req.alignment, desc, r);
            block.slots.push_back({offset, req.size});
            block.end = addOrFail(offset, req.size, desc, r);
            slotIndex = static_cast<uint32_t>(block.slots.size() - 1);
        }
        const Slot& slot = block.slots[slotIndex];
        occupy(block, slot.offset, slot.offset + req.size, r, plan.aliasedAfter);
        plan.memoryBlock = blockIndex;
        plan.memoryOffset = slot.offset;
        memory.blocks[blockIndex].residents.push_back(r);
        memory.blocks[blockIndex].size = std::max(memory.blocks[blockIndex].size, block.end);
        busy.push_back({plan.lastUse, {blockIndex, slotIndex}});
        std::push_heap(busy.begin(), busy.end(), later);
    }
    memory.blocks.resize(blockCount);
    for (const MemoryBlockPlan& b : memory.blocks) {
        if (b.size > std::numeric_limits<VkDeviceSize>::max() - memory.bytesWithAliasing)
            (void)checkedAdd(memory.bytesWithAliasing, b.size, "memory plan"); // throws
        memory.bytesWithAliasing += b.size;
    }

    // A new occupant's first barriers wait for everything the previous one did.
    std::vector<StageAccess>& uses = ws.uses;
    uses.assign(desc.resources.size(), StageAccess{});
    for (const PassPlan& p : graph.passes) {
        const PassDecl& pass = desc.passes[p.pass];
        for (const AccessDecl& a : pass.accesses) {
            const AccessInfo& info = accessInfo(a.access, pass.kind, ws.facts[a.resource].kind);
            uses[a.resource].stages |= info.stage;
            uses[a.resource].writes |= info.access & kWriteAccessBits;
        }
    }
    // What a new occupant waits for: its direct predecessors' stages and writes, and what
    // they in turn had to wait for. Chaining through a predecessor's barrier is not enough:
    // that barrier's memory dependency covers only the subresources it names, so bytes of
    // the predecessor's range that it never touched (a mip no pass uses, a buffer's padding
    // up to its memory size) still hold the older occupant's unflushed writes (the Vulkan
    // memory model makes writes available per barrier range, not per allocation; random case 327
    // of the property test: r0 -> r3, r3 touching mip 1 only -> r5). Predecessors come first
    // in first-use order, so one pass over `transient` computes every closure.
    std::vector<StageAccess>& waits = ws.waits;
    waits.assign(desc.resources.size(), StageAccess{});
    for (ResourceId r : transient)
        for (ResourceId before : graph.resources[r].aliasedAfter) {
            waits[r].stages |= uses[before].stages | waits[before].stages;
            waits[r].writes |= uses[before].writes | waits[before].writes;
        }
    auto waitFor = [&](ResourceId r) { return waits[r]; };
    std::vector<uint8_t>& bufferBarrierFound = ws.bufferBarrierFound;
    bufferBarrierFound.assign(desc.resources.size(), 0);
    for (uint32_t i = 0; i < graph.passes.size(); ++i) {
        PassPlan& p = graph.passes[i];
        for (ImageBarrier& b : p.barriers.images)
            if (b.oldLayout == VK_IMAGE_LAYOUT_UNDEFINED &&
                !graph.resources[b.resource].aliasedAfter.empty()) {
                const StageAccess w = waitFor(b.resource); // first touch of a mip: the memory changes hands
                b.srcStage |= w.stages;
                b.srcAccess |= w.writes;
            }
        for (BufferBarrier& b : p.barriers.buffers)
            if (graph.resources[b.resource].firstUse == i &&
                !graph.resources[b.resource].aliasedAfter.empty()) {
                const StageAccess w = waitFor(b.resource);
                b.srcStage |= w.stages;
                b.srcAccess |= w.writes;
                bufferBarrierFound[b.resource] = 1;
            }
    }
    for (ResourceId r : transient) {
        const ResourcePlan& plan = graph.resources[r];
        if (ws.facts[r].kind != ResourceKind::Buffer || plan.aliasedAfter.empty() || bufferBarrierFound[r])
            continue;
        PassPlan& first = graph.passes[plan.firstUse];
        const PassDecl& pass = desc.passes[first.pass];
        BufferBarrier b;
        b.resource = r;
        const StageAccess w = waitFor(r);
        b.srcStage = w.stages;
        b.srcAccess = w.writes;
        for (const AccessDecl& a : pass.accesses)
            if (a.resource == r) {
                const AccessInfo& info = accessInfo(a.access, pass.kind, ResourceKind::Buffer);
                b.dstStage |= info.stage;
                b.dstAccess |= info.access;
            }
        first.barriers.buffers.push_back(b);
    }
}

} // namespace glint::graph::detail
