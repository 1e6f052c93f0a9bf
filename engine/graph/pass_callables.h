#pragma once
// The execute callbacks of one RenderGraph, stored in a bump arena that keeps its memory
// when the graph is reset for the next frame. A std::function per pass would allocate for
// every lambda that captures more than two pointers, every frame (issue 13); here a frame
// that declares the same passes as the last one allocates nothing.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace glint::graph {

class PassContext;

class PassCallables {
    template <class T> struct IsStdFunction : std::false_type {};
    template <class R, class... A> struct IsStdFunction<std::function<R(A...)>> : std::true_type {};

public:
    static constexpr uint32_t kNone = UINT32_MAX;

    PassCallables() = default;
    PassCallables(const PassCallables& other);
    PassCallables& operator=(const PassCallables& other);
    PassCallables(PassCallables&& other) noexcept;
    PassCallables& operator=(PassCallables&&) noexcept;
    ~PassCallables() { truncate(0); }

    // Stores a copy of `f` (moved if an rvalue); returns its entry, or kNone for an empty
    // std::function or a null function pointer (a pass without commands).
    template <class F> uint32_t add(F&& f) {
        using D = std::decay_t<F>;
        if constexpr (std::is_pointer_v<std::remove_cvref_t<F>> || IsStdFunction<D>::value)
            if (!f)
                return kNone;
        void* memory = allocate(sizeof(D), alignof(D));
        ::new (memory) D(std::forward<F>(f));
        entries_.push_back({memory, &Ops<D>::table});
        if constexpr (!std::is_trivially_destructible_v<D>)
            destroyFrom_ = entries_.size();
        return static_cast<uint32_t>(entries_.size() - 1);
    }
    void invoke(uint32_t entry, PassContext& ctx) const {
        entries_[entry].ops->invoke(entries_[entry].object, ctx);
    }
    std::size_t size() const { return entries_.size(); }
    // Destroys the entries from `count` on (a rolled-back setup); their bytes stay used
    // until clear().
    void truncate(std::size_t count) noexcept;
    // Destroys every entry; the arena's blocks stay for the next frame.
    void clear() noexcept;

private:
    // One table per callable type: an entry is 16 bytes (a frame writes one per pass).
    struct OpsTable {
        void (*invoke)(void*, PassContext&);
        void (*destroy)(void*) noexcept; // null: trivially destructible, nothing to run
        void (*clone)(const void*, PassCallables&);
    };
    struct Entry {
        void* object;
        const OpsTable* ops;
    };
    template <class D> struct Ops {
        static void invoke(void* o, PassContext& ctx) { (*static_cast<D*>(o))(ctx); }
        static void destroy(void* o) noexcept { static_cast<D*>(o)->~D(); }
        static void clone(const void* o, PassCallables& into) { into.add(*static_cast<const D*>(o)); }
        static constexpr OpsTable table{&invoke, std::is_trivially_destructible_v<D> ? nullptr : &destroy,
                                        &clone};
    };
    struct Block {
        std::unique_ptr<std::byte[]> bytes;
        std::size_t size = 0;
    };
    // Bump allocation in the current block; allocateSlow moves on to the next block.
    void* allocate(std::size_t size, std::size_t align) {
        if (block_ < blocks_.size()) {
            Block& b = blocks_[block_];
            const auto address = reinterpret_cast<std::uintptr_t>(b.bytes.get()) + used_;
            const std::size_t start = used_ + ((align - address % align) % align);
            if (start + size <= b.size) {
                used_ = start + size;
                return b.bytes.get() + start;
            }
        }
        return allocateSlow(size, align);
    }
    void* allocateSlow(std::size_t size, std::size_t align);
    void copyFrom(const PassCallables& other);

    std::vector<Entry> entries_;
    // Entries from this one on have nothing to destroy: a frame of lambdas that capture
    // references and pointers (trivially destructible) is truncated without a call per pass.
    std::size_t destroyFrom_ = 0;
    std::vector<Block> blocks_;
    std::size_t block_ = 0; // the block being filled
    std::size_t used_ = 0;  // bytes used in it
};

// One pass's execute callback (empty for a pass that records nothing).
class PassExecute {
public:
    PassExecute() = default;
    PassExecute(const PassCallables* owner, uint32_t entry) : owner_(owner), entry_(entry) {}
    explicit operator bool() const { return owner_ != nullptr && entry_ != PassCallables::kNone; }
    void operator()(PassContext& ctx) const { owner_->invoke(entry_, ctx); }

private:
    const PassCallables* owner_ = nullptr;
    uint32_t entry_ = PassCallables::kNone;
};

} // namespace glint::graph
