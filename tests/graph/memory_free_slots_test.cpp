// The memory plan's free-slot search (graph/detail/memory_free_slots.h) against a plain scan
// of every slot, on random blocks: the size classes, their sorted order, the aligned-slot
// masks, more than 64 slots (several words per class) and more than 64 sizes (the fallback
// scan) must choose exactly the slot the scan chooses: the smallest free aligned one that
// fits, ties to the lowest index. The synthetic and random graphs of the other tests have
// one alignment and a few dozen slots, so they reach only the common path.
#include "graph/detail/memory_block.h"

#include <gtest/gtest.h>
#include <random>

using namespace glint::graph;
using namespace glint::graph::detail;

namespace {

// What takeFreeSlot must return, from the slots alone.
uint32_t referenceSlot(const BlockState& block, VkDeviceSize size, VkDeviceSize alignment) {
    uint32_t best = kInvalidId;
    for (uint32_t i = 0; i < block.slots.size(); ++i) {
        const Slot& s = block.slots[i];
        if (!s.free || s.merged || s.size < size || s.offset % alignment != 0)
            continue;
        if (best == kInvalidId || s.size < block.slots[best].size)
            best = i;
    }
    return best;
}

struct Shape {
    uint32_t sizes;      // distinct sizes to draw from (over 64: the fallback scan)
    uint32_t alignments; // 1: every resource aligned alike
    uint32_t slots;      // slots to make before taking and releasing
};

// Returns the block it ended with (for the caller to check what the run reached).
BlockState checkAgainstReference(const Shape& shape, uint32_t seed) {
    std::mt19937 rng(seed);
    BlockState block;
    block.reset(1);
    const VkDeviceSize alignments[] = {256, 4096, 65536, 768};
    auto draw = [&] {
        MemoryItem item;
        item.size = 256 * (1 + rng() % shape.sizes);
        item.alignment = alignments[rng() % shape.alignments];
        return item;
    };
    for (uint32_t i = 0; i < shape.slots; ++i) {
        const MemoryItem item = draw();
        const VkDeviceSize offset = (block.end + item.alignment - 1) / item.alignment * item.alignment;
        appendSlot(block, offset, item.size);
        block.end = offset + item.size;
    }
    for (uint32_t i = 0; i < shape.slots; ++i)
        if (rng() % 3 != 0)
            releaseSlot(block, i);
    for (uint32_t step = 0; step < 4 * shape.slots; ++step) {
        const MemoryItem item = draw();
        const uint32_t expected = referenceSlot(block, item.size, item.alignment);
        const uint32_t taken = takeFreeSlot(block, item);
        EXPECT_EQ(taken, expected) << "seed " << seed << " step " << step << " size " << item.size
                                   << " alignment " << item.alignment;
        if (taken != expected)
            return block;
        if (taken == kInvalidId && takeMergedRun(block, item) == kInvalidId) {
            const VkDeviceSize offset = (block.end + item.alignment - 1) / item.alignment * item.alignment;
            appendSlot(block, offset, item.size);
            block.end = offset + item.size;
        }
        // Release a random taken slot (merged slots are no longer slots).
        const auto i = static_cast<uint32_t>(rng() % block.slots.size());
        if (!block.slots[i].free && !block.slots[i].merged)
            releaseSlot(block, i);
    }
    return block;
}

} // namespace

TEST(MemoryFreeSlots, OneAlignmentFewSizesTakeTheSlotAScanTakes) {
    for (uint32_t seed = 0; seed < 200; ++seed)
        checkAgainstReference({6, 1, 24}, seed);
}

TEST(MemoryFreeSlots, MixedAlignmentsTakeTheSlotAScanTakes) {
    for (uint32_t seed = 0; seed < 200; ++seed)
        checkAgainstReference({6, 4, 24}, seed);
}

TEST(MemoryFreeSlots, MoreThan64SlotsTakeTheSlotAScanTakes) {
    for (uint32_t seed = 0; seed < 50; ++seed) {
        EXPECT_GT(checkAgainstReference({10, 1, 150}, seed).words, 1u);
        EXPECT_GT(checkAgainstReference({10, 4, 150}, seed).words, 1u);
    }
}

TEST(MemoryFreeSlots, MoreThan64SizesTakeTheSlotAScanTakes) {
    for (uint32_t seed = 0; seed < 50; ++seed) {
        checkAgainstReference({40, 1, 60}, seed); // up to 64 sizes: merged runs add more
        EXPECT_GT(checkAgainstReference({200, 2, 200}, seed).classSize.size(), kSortedClasses);
    }
}
