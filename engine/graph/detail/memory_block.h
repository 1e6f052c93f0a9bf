#pragma once
// Internal: one memory block of the memory plan (compile_memory.cpp): its slots, which of
// them are free, and the last user of every byte range ever occupied. Inline: these run
// for every transient resource of every frame.
//
// Free slots are a bit set scanned for the smallest fitting aligned one: a block has a few
// dozen slots, and a sorted list cost a search and a move on every release and every take.
// The last-user ranges are kept per slot, as linked lists in one node pool: every range lies
// inside one slot (slots only merge, never split), so occupying a slot walks its one or two
// ranges instead of searching the whole block's.
#include "graph/detail/compile_workspace.h"

#include <algorithm>
#include <bit>
#include <vector>

namespace glint::graph::detail {

// offset % alignment == 0 without a division for the usual power-of-two alignment.
inline bool aligned(VkDeviceSize offset, VkDeviceSize alignment) {
    if ((alignment & (alignment - 1)) == 0)
        return (offset & (alignment - 1)) == 0;
    return offset % alignment == 0;
}

// Sorts and deduplicates the handful of residents one new range overlaps (usually one).
inline void sortUnique(std::vector<ResourceId>& ids) {
    const std::size_t n = ids.size();
    if (n < 2)
        return;
    if (n == 2) {
        if (ids[0] == ids[1])
            ids.pop_back();
        else if (ids[1] < ids[0])
            std::swap(ids[0], ids[1]);
        return;
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

inline uint32_t newRange(BlockState& block, VkDeviceSize begin, VkDeviceSize end, ResourceId r,
                         uint32_t next) {
    uint32_t node = block.freeRange;
    if (node != kInvalidId) {
        block.freeRange = block.ranges[node].next;
    } else {
        node = static_cast<uint32_t>(block.ranges.size());
        block.ranges.emplace_back();
    }
    block.ranges[node] = {begin, end, r, next};
    return node;
}

// Makes `r` the last user of [begin, end) in the range list starting at `head` and appends
// to `waitFor` every earlier resident of any byte of it: the ranges starting inside it and
// the one before that reaches into it (the same ranges a search of the whole block's list
// finds, since the other slots' ranges lie outside this slot). O(ranges of the slot).
inline void occupy(BlockState& block, uint32_t& head, VkDeviceSize begin, VkDeviceSize end, ResourceId r,
                   std::vector<ResourceId>& waitFor) {
    std::vector<LastUser>& nodes = block.ranges;
    // Indices, not pointers: newRange below may grow `nodes`.
    uint32_t prev = kInvalidId, cur = head;                // kInvalidId as a predecessor: the list head
    uint32_t before = kInvalidId, beforePrev = kInvalidId; // the last range starting before `begin`
    while (cur != kInvalidId && nodes[cur].begin < begin) {
        beforePrev = prev;
        before = prev = cur;
        cur = nodes[cur].next;
    }
    uint32_t owner = prev; // the node linking to the first overlapped range
    uint32_t node = cur;
    if (before != kInvalidId && nodes[before].end > begin) {
        owner = beforePrev;
        node = before;
    }
    VkDeviceSize headBegin = 0, tailEnd = 0;
    ResourceId headUser = kInvalidId, tailUser = kInvalidId;
    bool any = false;
    while (node != kInvalidId && nodes[node].begin < end) {
        LastUser& u = nodes[node];
        waitFor.push_back(u.resource);
        if (!any) {
            headBegin = u.begin;
            headUser = u.resource;
            any = true;
        }
        tailEnd = u.end;
        tailUser = u.resource;
        const uint32_t next = u.next;
        u.next = block.freeRange; // back to the pool
        block.freeRange = node;
        node = next;
    }
    // The overlapped ranges become: the part before the new range, the new range, the part after.
    if (any && tailEnd > end)
        node = newRange(block, end, tailEnd, tailUser, node);
    node = newRange(block, begin, end, r, node);
    if (any && headBegin < begin)
        node = newRange(block, headBegin, begin, headUser, node);
    if (owner == kInvalidId)
        head = node;
    else
        nodes[owner].next = node;
    sortUnique(waitFor);
}

// Appends the range list of slot `from` to that of `into` (a merged run: `from` lies after
// `into`, so the joined list stays sorted).
inline void joinRanges(BlockState& block, uint32_t into, uint32_t from) {
    uint32_t& fromHead = block.slots[from].ranges;
    if (fromHead == kInvalidId)
        return;
    uint32_t* link = &block.slots[into].ranges;
    while (*link != kInvalidId)
        link = &block.ranges[*link].next;
    *link = fromHead;
    fromHead = kInvalidId;
}

inline void releaseSlot(BlockState& block, uint32_t slot) {
    block.slots[slot].free = true;
    block.freeMask[slot / 64] |= uint64_t(1) << (slot % 64);
    ++block.freeCount;
}

inline void forgetFree(BlockState& block, uint32_t slot) {
    Slot& s = block.slots[slot];
    if (s.free) {
        block.freeMask[slot / 64] &= ~(uint64_t(1) << (slot % 64));
        --block.freeCount;
    }
    s.free = false;
}

// The smallest free slot of at least `size` bytes whose offset `isAligned` accepts (ties:
// the lowest slot index); kInvalidId when there is none.
template <class IsAligned>
inline uint32_t smallestFreeSlot(const BlockState& block, VkDeviceSize size, IsAligned isAligned) {
    uint32_t best = kInvalidId;
    VkDeviceSize bestSize = ~VkDeviceSize(0);
    const Slot* slots = block.slots.data();
    for (std::size_t w = 0; w < block.freeMask.size(); ++w)
        for (uint64_t bits = block.freeMask[w]; bits != 0; bits &= bits - 1) {
            const auto i = static_cast<uint32_t>(w * 64 + static_cast<unsigned>(std::countr_zero(bits)));
            const Slot& s = slots[i];
            if (s.size < bestSize && s.size >= size && isAligned(s.offset)) {
                best = i;
                bestSize = s.size;
                if (bestSize == size) // nothing smaller fits, and later slots lose the tie
                    return best;
            }
        }
    return best;
}

// The smallest free slot that fits (ties: the lowest slot index) at an aligned offset,
// taken; kInvalidId when there is none. A scan of the free slots' bits: a block has a few
// dozen slots, and keeping a sorted list instead cost a search and a move on every release
// and every take.
inline uint32_t takeFreeSlot(BlockState& block, const MemoryItem& item) {
    if (block.freeCount == 0)
        return kInvalidId;
    const VkDeviceSize alignment = item.alignment;
    const uint32_t best =
        (alignment & (alignment - 1)) == 0 // a power of two: a mask instead of a division
            ? smallestFreeSlot(block, item.size,
                               [mask = alignment - 1](VkDeviceSize o) { return (o & mask) == 0; })
            : smallestFreeSlot(block, item.size, [alignment](VkDeviceSize o) { return o % alignment == 0; });
    if (best != kInvalidId)
        forgetFree(block, best);
    return best;
}

// When no single free slot fits: the smallest run of neighbouring free slots that does
// (the last run may grow past the block's end), merged into one slot. kInvalidId when there
// is none.
inline uint32_t takeMergedRun(BlockState& block, const MemoryItem& req) {
    if (block.freeCount == 0) // every run starts at a free slot
        return kInvalidId;
    const auto count = static_cast<uint32_t>(block.slots.size());
    uint32_t bestFirst = kInvalidId, bestLast = 0;
    VkDeviceSize bestSize = ~VkDeviceSize(0);
    for (uint32_t first = 0; first < count; ++first) {
        const Slot& start = block.slots[first];
        if (!start.free || start.merged || !aligned(start.offset, req.alignment))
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
        if (i != bestFirst) {
            s.merged = true;
            joinRanges(block, bestFirst, i);
        }
    }
    merged.size = bestSize;
    block.end = std::max(block.end, merged.offset + merged.size);
    return bestFirst;
}

} // namespace glint::graph::detail
