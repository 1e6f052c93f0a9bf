#include "graph/pass_callables.h"

#include <algorithm>
#include <cstdint>

namespace glint::graph {
namespace {

// Big enough for a frame of typical passes (a few dozen bytes of captures each) in one or
// two blocks; a larger callable gets a block of its own size.
constexpr std::size_t kBlockBytes = 16 * 1024;

// The first offset at or after `used` where `base + offset` is aligned to `align`.
std::size_t alignedOffset(const std::byte* base, std::size_t used, std::size_t align) {
    const auto address = reinterpret_cast<std::uintptr_t>(base) + used;
    return used + ((align - address % align) % align);
}

} // namespace

PassCallables::PassCallables(const PassCallables& other) {
    copyFrom(other);
}

PassCallables& PassCallables::operator=(const PassCallables& other) {
    if (this != &other) {
        clear();
        copyFrom(other);
    }
    return *this;
}

PassCallables::PassCallables(PassCallables&& other) noexcept
    : entries_(std::move(other.entries_)), destroyFrom_(other.destroyFrom_),
      blocks_(std::move(other.blocks_)), block_(other.block_), used_(other.used_) {
    // The moved-from object destroys nothing (its destructor runs truncate(0)).
    other.entries_.clear();
    other.destroyFrom_ = 0;
    other.blocks_.clear();
    other.block_ = other.used_ = 0;
}

PassCallables& PassCallables::operator=(PassCallables&& other) noexcept {
    if (this != &other) {
        truncate(0);
        entries_ = std::move(other.entries_);
        destroyFrom_ = other.destroyFrom_;
        blocks_ = std::move(other.blocks_);
        block_ = other.block_;
        used_ = other.used_;
        other.entries_.clear();
        other.destroyFrom_ = 0;
        other.blocks_.clear();
        other.block_ = other.used_ = 0;
    }
    return *this;
}

void PassCallables::copyFrom(const PassCallables& other) {
    // Entry i of the copy is a copy of entry i: the passes' entry numbers stay valid.
    entries_.reserve(other.entries_.size());
    for (const Entry& e : other.entries_)
        e.ops->clone(e.object, *this);
}

void PassCallables::truncate(std::size_t count) noexcept {
    while (destroyFrom_ > count) {
        // Back to front, as before; trivially destructible entries have no destroy.
        entries_.resize(destroyFrom_);
        const Entry& e = entries_.back();
        if (e.ops->destroy)
            e.ops->destroy(e.object);
        entries_.pop_back();
        --destroyFrom_;
    }
    if (entries_.size() > count)
        entries_.resize(count);
}

void PassCallables::clear() noexcept {
    truncate(0);
    block_ = 0;
    used_ = 0;
}

void* PassCallables::allocateSlow(std::size_t size, std::size_t align) {
    for (; block_ < blocks_.size(); ++block_, used_ = 0) {
        Block& b = blocks_[block_];
        const std::size_t start = alignedOffset(b.bytes.get(), used_, align);
        if (start + size <= b.size) {
            used_ = start + size;
            return b.bytes.get() + start;
        }
    }
    // operator new[] memory is aligned for any fundamental type; over-aligned captures get
    // their alignment as slack.
    const std::size_t bytes = std::max(kBlockBytes, size + align);
    blocks_.push_back({std::make_unique<std::byte[]>(bytes), bytes});
    block_ = blocks_.size() - 1;
    const std::size_t start = alignedOffset(blocks_.back().bytes.get(), 0, align);
    used_ = start + size;
    return blocks_.back().bytes.get() + start;
}

} // namespace glint::graph
