#pragma once
// Internal: one memory block of the memory plan (compile_memory.cpp): its slots' merging
// and the last user of every byte range ever occupied (which slots are free, and the search
// among them: memory_free_slots.h). Inline: these run for every transient resource of every
// frame.
//
// The last-user ranges are kept per slot, as linked lists in one node pool: every range
// lies inside one slot (slots only merge, never split), so occupying a slot walks its one or
// two ranges instead of searching the whole block's.
#include "graph/detail/memory_free_slots.h"

#include <algorithm>
#include <bit>
#include <vector>

namespace glint::graph::detail {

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

// Most often a new resident starts where the first range of its slot's list starts and ends
// within it (at 10,000 passes: the same end in half the placements, an earlier one in a
// quarter): that range's user is the only one to wait for, and the new resident takes the
// range over, or its front part. What occupy() would make of it, without its walk. Returns
// that user; kInvalidId: some other case, for occupy().
inline ResourceId handOver(BlockState& block, uint32_t& head, VkDeviceSize begin, VkDeviceSize end,
                           ResourceId r) {
    if (head == kInvalidId)
        return kInvalidId;
    LastUser& first = block.ranges[head];
    // Bitwise: which of these fails is unpredictable, whether all hold less so.
    if (!(unsigned(first.begin == begin) & unsigned(first.end >= end) & unsigned(begin < end)))
        return kInvalidId;
    const ResourceId before = first.resource;
    if (first.end == end) {
        first.resource = r;
    } else {
        first.begin = end; // the older user keeps the rest
        head = newRange(block, begin, end, r, head);
    }
    return before;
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
    merged.sizeClass = classOf(block, bestSize); // taken: in no class's free bits until released
    block.end = std::max(block.end, merged.offset + merged.size);
    return bestFirst;
}

} // namespace glint::graph::detail
