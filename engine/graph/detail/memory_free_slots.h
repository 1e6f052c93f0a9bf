#pragma once
// Internal: the free slots of one memory block (compile_memory.cpp) and the search for the
// smallest one that fits a resource, ties to the lowest slot index. Inline: these run for
// every transient resource of every frame.
//
// A block's slots have a handful of distinct sizes (formats times resolutions), far fewer
// than free slots, so the free slots are kept per size: one bit set per size class, the
// classes sorted by size. The search builds a mask of the classes that fit and have a free
// aligned slot, and takes the lowest bit: no test per free slot and no data-dependent
// branch. (At 10,000 passes the per-slot "does it fit, is it smaller" test of a scan over
// every free slot mispredicted about three times per resource.) A block with more than 64
// distinct sizes keeps its classes unsorted from then on and searches its free slots one by
// one (the whole-block bit set `freeMask`), as before the classes.
#include "graph/detail/compile_workspace.h"

#include <algorithm>
#include <bit>
#include <vector>

namespace glint::graph::detail {

// Classes kept sorted by size, searched through one 64-bit mask.
inline constexpr uint32_t kSortedClasses = 64;

// offset % alignment == 0 without a division for the usual power-of-two alignment.
inline bool aligned(VkDeviceSize offset, VkDeviceSize alignment) {
    if ((alignment & (alignment - 1)) == 0)
        return (offset & (alignment - 1)) == 0;
    return offset % alignment == 0;
}

inline uint64_t slotBit(uint32_t slot) {
    return uint64_t(1) << (slot % 64);
}

// The class of `size`, added when no slot of the block had that size yet: in size order
// while there are at most kSortedClasses (the slots of later classes move up one), else at
// the end. Runs when a slot is made or merged, not per search.
inline uint32_t classOf(BlockState& block, VkDeviceSize size) {
    const auto count = static_cast<uint32_t>(block.classSize.size());
    for (uint32_t c = 0; c < count; ++c)
        if (block.classSize[c] == size)
            return c;
    uint32_t at = count;
    if (count < kSortedClasses)
        while (at > 0 && block.classSize[at - 1] > size)
            --at;
    const uint32_t words = block.words;
    block.classSize.insert(block.classSize.begin() + at, size);
    block.classFree.insert(block.classFree.begin() + std::ptrdiff_t(at) * words, words, 0);
    if (at != count) {
        for (Slot& s : block.slots)
            s.sizeClass += s.sizeClass >= at ? 1 : 0;
        if (count < kSortedClasses) { // the classes from `at` on move up one bit
            const uint64_t below = (uint64_t(1) << at) - 1;
            block.classHasFree = (block.classHasFree & below) | ((block.classHasFree & ~below) << 1);
        }
    }
    return at;
}

// Whether each slot starts at a multiple of `alignment` (one test per slot, whenever a
// resource's alignment differs from the last one's: they rarely do).
inline void markAligned(BlockState& block, VkDeviceSize alignment) {
    block.alignedFor = alignment;
    block.unaligned = 0;
    std::fill(block.alignedMask.begin(), block.alignedMask.end(), 0);
    for (uint32_t i = 0; i < block.slots.size(); ++i)
        if (aligned(block.slots[i].offset, alignment))
            block.alignedMask[i / 64] |= slotBit(i);
        else
            ++block.unaligned;
}

// The next slot starts a new 64-slot word: every class gets one more word.
inline void addWord(BlockState& block) {
    const uint32_t words = block.words;
    const std::size_t classes = block.classSize.size();
    block.classFree.resize(classes * (words + 1));
    for (std::size_t c = classes; c-- > 0;) { // back to front: each row moves up
        for (uint32_t w = words; w-- > 0;)
            block.classFree[c * (words + 1) + w] = block.classFree[c * words + w];
        block.classFree[c * (words + 1) + words] = 0;
    }
    block.freeMask.push_back(0);
    block.alignedMask.push_back(0);
    block.words = words + 1;
}

// A new slot, taken (not free). Returns its index.
inline uint32_t appendSlot(BlockState& block, VkDeviceSize offset, VkDeviceSize size) {
    const auto index = static_cast<uint32_t>(block.slots.size());
    if (index == block.words * 64)
        addWord(block);
    Slot s;
    s.offset = offset;
    s.size = size;
    block.slots.push_back(s);
    block.slots.back().sizeClass = classOf(block, size); // after push_back: classOf renumbers slots
    if (block.alignedFor != 0) {
        if (aligned(offset, block.alignedFor))
            block.alignedMask[index / 64] |= slotBit(index);
        else
            ++block.unaligned;
    }
    return index;
}

inline uint64_t& classWord(BlockState& block, const Slot& s, uint32_t slot) {
    return block.classFree[std::size_t(s.sizeClass) * block.words + slot / 64];
}

// Bit c of classHasFree, meaningful while the classes are sorted (c < 64).
inline uint64_t classBit(const Slot& s) {
    return uint64_t(1) << (s.sizeClass % 64);
}

inline void releaseSlot(BlockState& block, uint32_t slot) {
    Slot& s = block.slots[slot];
    s.free = true;
    classWord(block, s, slot) |= slotBit(slot);
    block.freeMask[slot / 64] |= slotBit(slot);
    block.classHasFree |= classBit(s);
    ++block.freeCount;
}

// Takes the free slot `slot`, whose bit is in `word` (classWord()).
inline void takeSlot(BlockState& block, Slot& s, uint32_t slot, uint64_t& word) {
    const uint64_t left = word &= ~slotBit(slot);
    block.freeMask[slot / 64] &= ~slotBit(slot);
    --block.freeCount;
    bool empty = left == 0;
    if (block.words > 1) { // the class's other words (tested first: `empty` is unpredictable)
        const uint64_t* row = block.classFree.data() + std::size_t(s.sizeClass) * block.words;
        for (uint32_t w = 0; w < block.words; ++w)
            empty &= row[w] == 0;
    }
    block.classHasFree &= ~(uint64_t(empty) << (s.sizeClass % 64));
    s.free = false;
}

inline void forgetFree(BlockState& block, uint32_t slot) {
    Slot& s = block.slots[slot];
    if (s.free)
        takeSlot(block, s, slot, classWord(block, s, slot));
}

// With more than kSortedClasses sizes: every free slot in turn, the smallest aligned one of
// at least `size` bytes (ties: the lowest slot index); kInvalidId when there is none.
inline uint32_t smallestFreeSlot(const BlockState& block, VkDeviceSize size, VkDeviceSize alignment) {
    uint32_t best = kInvalidId;
    VkDeviceSize bestSize = ~VkDeviceSize(0);
    const Slot* slots = block.slots.data();
    for (uint32_t w = 0; w < block.words; ++w)
        for (uint64_t bits = block.freeMask[w]; bits != 0; bits &= bits - 1) {
            const auto i = static_cast<uint32_t>(w * 64 + static_cast<unsigned>(std::countr_zero(bits)));
            const Slot& s = slots[i];
            if (s.size < bestSize && s.size >= size && aligned(s.offset, alignment)) {
                best = i;
                bestSize = s.size;
                if (bestSize == size) // nothing smaller fits, and later slots lose the tie
                    return best;
            }
        }
    return best;
}

// The sorted classes that have a free slot at an offset `alignedMask` accepts and a size of
// at least `size`: bit c for class c. Bitwise tests, not &&, which would compile to branches.
inline uint64_t fittingClasses(const BlockState& block, VkDeviceSize size) {
    const auto classes = static_cast<uint32_t>(block.classSize.size());
    const VkDeviceSize* sizes = block.classSize.data();
    const uint64_t* free = block.classFree.data();
    const uint64_t* alignedMask = block.alignedMask.data();
    const uint32_t words = block.words;
    uint64_t fitting = 0;
    if (words == 1) { // up to 64 slots: one word per class
        const uint64_t mask = alignedMask[0];
        for (uint32_t c = 0; c < classes; ++c)
            fitting |= uint64_t(unsigned((free[c] & mask) != 0) & unsigned(sizes[c] >= size)) << c;
        return fitting;
    }
    for (uint32_t c = 0; c < classes; ++c) {
        uint64_t any = 0;
        for (uint32_t w = 0; w < words; ++w)
            any |= free[std::size_t(c) * words + w] & alignedMask[w];
        fitting |= uint64_t(unsigned(any != 0) & unsigned(sizes[c] >= size)) << c;
    }
    return fitting;
}

// How many of the n (>= 1) sorted sizes are smaller than `size`: a binary search whose
// steps select instead of branching (and whose trip count depends on n only).
inline uint32_t sizesBelow(const VkDeviceSize* sizes, uint32_t n, VkDeviceSize size) {
    const VkDeviceSize* base = sizes;
    while (n > 1) {
        const uint32_t half = n / 2;
        base = base[half] < size ? base + half : base;
        n -= half;
    }
    return static_cast<uint32_t>(base - sizes) + (*base < size ? 1 : 0);
}

// The smallest free slot that fits (ties: the lowest slot index) at an aligned offset,
// taken; kInvalidId when there is none. The classes are sorted by size, so the first
// fitting class is the smallest size, and its lowest free aligned bit the lowest index.
// When every slot is aligned (the usual case: one alignment for all), the fitting classes
// are those with a free slot from the first size that fits on.
inline uint32_t takeFreeSlot(BlockState& block, const MemoryItem& item) {
    const auto classes = static_cast<uint32_t>(block.classSize.size());
    if (classes > kSortedClasses) {
        const uint32_t slot =
            block.freeCount == 0 ? kInvalidId : smallestFreeSlot(block, item.size, item.alignment);
        if (slot != kInvalidId)
            forgetFree(block, slot);
        return slot;
    }
    if (block.classHasFree == 0) // nothing free
        return kInvalidId;
    if (block.alignedFor != item.alignment)
        markAligned(block, item.alignment);
    uint64_t fitting;
    if (block.unaligned == 0) {
        const uint32_t below = sizesBelow(block.classSize.data(), classes, item.size);
        fitting = below < 64 ? block.classHasFree & (~uint64_t(0) << below) : 0;
    } else {
        fitting = fittingClasses(block, item.size);
    }
    if (fitting == 0)
        return kInvalidId;
    const auto best = static_cast<uint32_t>(std::countr_zero(fitting));
    uint64_t* row = block.classFree.data() + std::size_t(best) * block.words;
    uint32_t w = 0;
    uint64_t bits = row[0] & block.alignedMask[0];
    while (bits == 0) { // a fitting class has a free aligned slot in some word
        ++w;
        bits = row[w] & block.alignedMask[w];
    }
    const auto slot = w * 64 + static_cast<uint32_t>(std::countr_zero(bits));
    takeSlot(block, block.slots[slot], slot, row[w]);
    return slot;
}

} // namespace glint::graph::detail
