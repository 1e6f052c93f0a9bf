#pragma once
// What a user declared, as plain data: the compiler's only input.
#include "graph/graph_types.h"

#include <string>
#include <vector>

namespace glint::graph {

struct ResourceDecl {
    std::string name;
    ResourceKind kind = ResourceKind::Texture;
    TextureDesc texture;
    BufferDesc buffer;
    bool imported = false;
    ImportedState importedState;
    // For an imported texture: its real extent and mips (the graph does not own it).
    Extent importedExtent;
    uint32_t importedMips = 1;
    // For an imported image: the usage it was created with (0: not known, e.g. a shape-only
    // import); every access must fit it.
    VkImageUsageFlags importedImageUsage = 0;
    // History pair: `previous` holds the value `current` had at the end of the last frame.
    // Both live across frames in their own memory (never aliased).
    ResourceId historyOf = kInvalidId; // set on the previous-frame resource
    bool hasHistory = false;           // set on the current-frame resource
    VkImageLayout historyLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
};

struct AccessDecl {
    ResourceId resource = kInvalidId;
    uint32_t version = 0; // the version read, or overwritten by a write (which makes version+1)
    Access access = Access::SampledRead;
    SubresourceRange range;
    std::optional<ClearValue> clear; // attachments only
};

struct PassDecl {
    std::string name;
    PassKind kind = PassKind::Compute;
    std::vector<AccessDecl> accesses;
    bool sideEffect = false; // never culled (e.g. writes outside the graph, readbacks)
};

struct OutputDecl {
    ResourceId resource = kInvalidId;
};

struct GraphDesc {
    Extent outputExtent;
    std::vector<ResourceDecl> resources;
    std::vector<PassDecl> passes;
    std::vector<OutputDecl> outputs;
};

} // namespace glint::graph
