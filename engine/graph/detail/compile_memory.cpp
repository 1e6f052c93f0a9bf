// Phase 6: memory plan. Transient resources whose lifetimes do not overlap share memory.
// Resources are visited in order of first use; each takes the smallest free slot (a
// range of a block whose last occupant is done) that fits it, growing the slot at the
// end of the block if that one is free, else a new slot is appended. O(n + passes) to sort,
// then per resource O(log sizes + ranges of its slot): free slots are kept per slot size
// (memory_free_slots.h), ranges per slot (memory_block.h).
//
// Who must be waited for is tracked by byte range, not by slot: a slot can be larger than
// its occupant (a smaller resource took a bigger free slot, or a merged run outgrew it), so
// the slot's last occupant does not cover all of it, and bytes beyond it were last used by
// older residents. Each block keeps, for every byte range ever occupied, the resource that
// used it last; a new resident waits, in its first barriers, for every one of them that its
// range overlaps, and then becomes the last user of its range. The plan runs before the
// barrier plan, which adds those waits (Workspace::waits) to the barriers it makes
// (compile_barrier_alias.cpp): no second walk over every pass's barriers.
//
// Costs (issue 13): one walk over the ResourcePlans gathers the resources (in first-use
// order already when they are declared in it; else a counting sort), released through one
// list per last-use pass instead of a heap, and read from one small MemoryItem each instead
// of the 88-byte ResourcePlan; the stages and writes of every resource come from
// planLifetimes' walk over the accesses. At 10,000 passes branch mispredictions cost as
// much as instructions, so the hot tests (the free-slot search, a slot's hand-over) are
// bitwise where their outcome is unpredictable.
#include "graph/detail/access_info.h"
#include "graph/detail/compile_phases.h"
#include "graph/detail/declaration_checks.h"
#include "graph/detail/memory_block.h"

#include <algorithm>
#include <limits>

namespace glint::graph::detail {
namespace {

// Overflow-checked sums whose message (naming the resource) is built only on failure:
// this runs for every transient resource of every frame.
inline VkDeviceSize addOrFail(VkDeviceSize a, VkDeviceSize b, const GraphDesc& desc, ResourceId r) {
    if (b > std::numeric_limits<VkDeviceSize>::max() - a) [[unlikely]]
        return checkedAdd(a, b, resourceLabel(desc, r) + " memory"); // throws with the message
    return a + b;
}

inline VkDeviceSize alignOrFail(VkDeviceSize value, VkDeviceSize alignment, const GraphDesc& desc,
                                ResourceId r) {
    if (alignment <= 1)
        return value;
    return addOrFail(value, alignment - 1, desc, r) / alignment * alignment;
}

// Stable counting sort of the items by first use (pass indices are small integers;
// std::stable_sort allocates a buffer on every call), into ws.items.
void sortByFirstUse(Workspace& ws, uint32_t passCount) {
    std::vector<uint32_t>& start = ws.firstUseStart;
    start.assign(std::size_t(passCount) + 1, 0);
    uint32_t* next = start.data();
    for (const MemoryItem& item : ws.items)
        ++next[item.firstUse + 1];
    for (uint32_t p = 0; p < passCount; ++p)
        next[p + 1] += next[p];
    ws.sortedItems.resize(ws.items.size());
    for (const MemoryItem& item : ws.items)
        ws.sortedItems[next[item.firstUse]++] = item;
    std::swap(ws.items, ws.sortedItems); // both keep their capacity
}

// The transient resources with their requirements, sorted by first use, ties in declaration
// order, in one walk over the ResourcePlans (which asks for the requirements in declaration
// order, as before). Resources are usually declared in first-use order, and then the walk's
// order is already the sorted one; otherwise a counting sort follows. Every other resource
// gets no alias wait. Returns whether any of them has size 0.
bool gatherTransient(const GraphDesc& desc, const RequirementsFn& requirements, Workspace& ws,
                     CompiledGraph& graph) {
    MemoryPlan& memory = graph.memory;
    const auto resourceCount = static_cast<ResourceId>(desc.resources.size());
    ResourcePlan* plans = graph.resources.data();
    const ResourceFacts* facts = ws.facts.data();
    StageAccess* waits = ws.waits.data();
    ws.items.resize(resourceCount);
    MemoryItem* items = ws.items.data();
    uint32_t count = 0;
    uint32_t lastFirstUse = 0;
    bool sorted = true;
    bool zeroSized = false;
    for (ResourceId r = 0; r < resourceCount; ++r) {
        ResourcePlan& plan = plans[r];
        if (!plan.used || !plan.aliasable) {
            waits[r] = StageAccess{};
            continue;
        }
        MemoryRequirements req = requirements(r, desc.resources[r], plan);
        req.alignment = std::max<VkDeviceSize>(1, req.alignment);
        // Bounded so that offsets, ends and merged spans below stay far from wrapping.
        constexpr VkDeviceSize kMaxBytes = VkDeviceSize(1) << 56;
        if (req.size > kMaxBytes || req.alignment > kMaxBytes) [[unlikely]]
            throw GraphError("render graph: " + resourceLabel(desc, r) + " needs " +
                             std::to_string(req.size) + " bytes aligned to " + std::to_string(req.alignment) +
                             ", more than any memory plan can place");
        plan.memorySize = req.size;
        memory.bytesWithoutAliasing = addOrFail(memory.bytesWithoutAliasing, req.size, desc, r);
        MemoryItem& item = items[count++];
        item.size = req.size;
        item.alignment = req.alignment;
        item.typeBits = req.memoryTypeBits;
        item.firstUse = plan.firstUse;
        item.lastUse = plan.lastUse;
        item.resource = r;
        item.buffer = facts[r].kind == ResourceKind::Buffer;
        sorted &= plan.firstUse >= lastFirstUse;
        lastFirstUse = plan.firstUse;
        zeroSized |= req.size == 0;
    }
    ws.items.resize(count);
    if (!sorted)
        sortByFirstUse(ws, static_cast<uint32_t>(graph.passes.size()));
    return zeroSized;
}

// The block of `typeBits` (one per memory type; a graph uses a handful), a new one without
// aliasing or when there is none yet.
uint32_t blockFor(uint32_t typeBits, bool aliasing, Workspace& ws, uint32_t& blockCount, MemoryPlan& memory) {
    std::vector<BlockState>& blocks = ws.blocks;
    if (aliasing)
        for (uint32_t b = 0; b < blockCount; ++b)
            if (blocks[b].typeBits == typeBits)
                return b;
    const uint32_t index = blockCount++;
    if (blocks.size() < blockCount)
        blocks.emplace_back();
    blocks[index].reset(typeBits);
    if (memory.blocks.size() < blockCount)
        memory.blocks.emplace_back();
    MemoryBlockPlan& planned = memory.blocks[index];
    planned.size = 0;
    planned.memoryTypeBits = typeBits;
    planned.residents.clear();
    return index;
}

} // namespace

void planMemory(const GraphDesc& desc, const CompileOptions& options, const RequirementsFn& requirements,
                Workspace& ws, CompiledGraph& graph) {
    MemoryPlan& memory = graph.memory;
    memory.aliasing = options.aliasing;
    memory.bytesWithAliasing = 0;
    memory.bytesWithoutAliasing = 0;
    const std::size_t resourceCount = desc.resources.size();
    ws.waits.resize(resourceCount); // every entry is written before it is read
    const bool zeroSized = gatherTransient(desc, requirements, ws, graph);
    std::vector<MemoryItem>& items = ws.items;
    const auto passCount = static_cast<uint32_t>(graph.passes.size());
    ResourcePlan* plans = graph.resources.data();

    // A new occupant's first barriers wait for everything the previous one did.
    //
    // What a new occupant waits for: its direct predecessors' stages and writes, and what
    // they in turn had to wait for. Chaining through a predecessor's barrier is not enough:
    // that barrier's memory dependency covers only the subresources it names, so bytes of
    // the predecessor's range that it never touched (a mip no pass uses, a buffer's padding
    // up to its memory size) still hold the older occupant's unflushed writes (the Vulkan
    // memory model makes writes available per barrier range, not per allocation; random case 327
    // of the property test: r0 -> r3, r3 touching mip 1 only -> r5). Predecessors are placed
    // first (first-use order), so each closure is complete when its resource is placed.
    const StageAccess* uses = ws.uses.data();
    StageAccess* waits = ws.waits.data();
    ws.aliasState.assign(resourceCount, 0);
    uint8_t* aliasState = ws.aliasState.data();

    // Blocks (and the plan's blocks) are reused in place: `blockCount` of them are live.
    std::vector<BlockState>& blocks = ws.blocks;
    uint32_t blockCount = 0;
    uint32_t lastBlock = 0;
    // Alias successors that are buffers, in first-use order: the barrier plan gives each
    // its wait (compile_barrier_alias.cpp).
    ws.aliasedBuffers.clear();
    // Occupied slots by the pass after which they become free: one list per pass index.
    ws.releaseHead.assign(passCount, kInvalidId);
    uint32_t* releaseHead = ws.releaseHead.data();
    uint32_t released = 0; // the lists of passes before this one have been released

    MemoryItem* const itemData = items.data();
    const auto itemCount = static_cast<uint32_t>(items.size());
    for (uint32_t k = 0; k < itemCount; ++k) {
        MemoryItem& item = itemData[k];
        for (; released < item.firstUse; ++released)
            for (uint32_t j = releaseHead[released]; j != kInvalidId; j = itemData[j].nextRelease)
                releaseSlot(blocks[itemData[j].block], itemData[j].slot);
        const ResourceId r = item.resource;
        // With aliasing each memory type has one block, so the last one used is the one the
        // search would find when the types match (they almost always do).
        const uint32_t blockIndex =
            options.aliasing && blockCount != 0 && blocks[lastBlock].typeBits == item.typeBits
                ? lastBlock
                : blockFor(item.typeBits, options.aliasing, ws, blockCount, memory);
        lastBlock = blockIndex;
        BlockState& block = blocks[blockIndex];
        uint32_t slotIndex = takeFreeSlot(block, item);
        if (slotIndex == kInvalidId)
            slotIndex = takeMergedRun(block, item);
        if (slotIndex == kInvalidId) {
            const VkDeviceSize offset = alignOrFail(block.end, item.alignment, desc, r);
            const VkDeviceSize end = addOrFail(offset, item.size, desc, r);
            slotIndex = appendSlot(block, offset, item.size);
            block.end = end;
        }
        const VkDeviceSize offset = block.slots[slotIndex].offset;
        ResourcePlan& plan = plans[r];
        // Each slot keeps the ranges inside it. A slot of size 0 can sit at another slot's
        // offset (and a merged run can grow over it), where that split would change which
        // ranges overlap: with any resource of size 0 the block keeps one list for all.
        uint32_t& head = zeroSized ? block.allRanges : block.slots[slotIndex].ranges;
        std::vector<ResourceId>& after = plan.aliasedAfter;
        StageAccess wait;
        if (const ResourceId before = handOver(block, head, offset, offset + item.size, r);
            before != kInvalidId) {
            after.push_back(before);
            wait.stages = uses[before].stages | waits[before].stages;
            wait.writes = uses[before].writes | waits[before].writes;
        } else {
            occupy(block, head, offset, offset + item.size, r, after);
            for (ResourceId earlier : after) {
                wait.stages |= uses[earlier].stages | waits[earlier].stages;
                wait.writes |= uses[earlier].writes | waits[earlier].writes;
            }
        }
        waits[r] = wait;
        plan.memoryBlock = blockIndex;
        plan.memoryOffset = offset;
        memory.blocks[blockIndex].residents.push_back(r);
        item.block = blockIndex;
        item.slot = slotIndex;
        item.nextRelease = releaseHead[item.lastUse];
        releaseHead[item.lastUse] = k;
        if (item.buffer && !after.empty()) { // images take their wait from `waits` alone
            aliasState[r] = 1;
            ws.aliasedBuffers.push_back(r);
        }
    }
    memory.blocks.resize(blockCount);
    for (uint32_t b = 0; b < blockCount; ++b) {
        // A block's end only grows, so its last value is the largest any resident saw.
        memory.blocks[b].size = blocks[b].end;
        if (blocks[b].end > std::numeric_limits<VkDeviceSize>::max() - memory.bytesWithAliasing)
            (void)checkedAdd(memory.bytesWithAliasing, blocks[b].end, "memory plan"); // throws
        memory.bytesWithAliasing += blocks[b].end;
    }
}

} // namespace glint::graph::detail
