#pragma once
// The declarations of the last compiled frame, kept so that GraphExecutor can tell exactly
// (field by field, no hash and so no collision) whether a new frame's declarations and
// options equal them, and then reuse the plan and the physical resources behind it.
// Saving keeps capacity: after the first frames, neither save() nor matches() allocates.
#include "graph/compiler.h"
#include "graph/graph_desc.h"

#include <cstdint>
#include <vector>

namespace glint::graph {

class PlanSnapshot {
public:
    // True when `desc` and `options` equal those of the last save(), every field of every
    // declaration (floats bit for bit). False before any save() and after forget().
    bool matches(const GraphDesc& desc, const CompileOptions& options) const;
    // Remembers `desc` and `options` (after a successful compile).
    void save(const GraphDesc& desc, const CompileOptions& options);
    void forget() { valid_ = false; }

    // The imported resources of the saved declarations, in id order: what a reused frame
    // must still bind (the graph's Vulkan objects may change from frame to frame).
    const std::vector<ResourceId>& imports() const { return imports_; }

    // A name as compared: its length and, up to 16 bytes, two words that determine its
    // bytes; a longer name's bytes live in names_ from `longAt`.
    struct Name {
        uint64_t size = 0;
        uint64_t first = 0, second = 0;
        uint64_t longAt = 0;
    };
    // A resource as saved: its name, then the bytes of every ResourceDecl field after the
    // name, at the offsets they have in ResourceDecl (so one mask skips the padding).
    struct alignas(16) Resource {
        Name name;
        unsigned char fields[144];
    };
    struct Pass {
        Name name;
        PassKind kind = PassKind::Compute;
        bool sideEffect = false;
        uint32_t firstAccess = 0, accessCount = 0;
    };

private:
    bool valid_ = false;
    CompileOptions options_;
    Extent outputExtent_;
    std::vector<Resource> resources_;
    std::vector<Pass> passes_;
    std::vector<AccessDecl> accesses_; // every pass's, one after another
    std::vector<OutputDecl> outputs_;
    std::vector<char> names_; // names longer than 16 bytes
    std::vector<ResourceId> imports_;
};

} // namespace glint::graph
