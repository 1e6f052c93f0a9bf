#pragma once
// Internal: the working storage of one GraphCompiler. Every phase's scratch lives here and
// keeps its capacity from one compile to the next, so a frame whose graph has the same
// shape as the last one compiles without touching the heap (issue 13). Each phase resets
// what it uses at its start: a compile that threw leaves nothing a later one depends on.
#include "graph/compiler.h"

#include <string_view>
#include <utility>
#include <vector>

namespace glint::gpu {
struct FormatInfo;
}
namespace glint::graph {
struct AccessInfo;
}

namespace glint::graph::detail {

// Who produces, reads and overwrites each version of each resource.
struct VersionUse {
    PassId producer = kInvalidId;
    std::vector<PassId> readers;     // passes that need this version's content
    std::vector<PassId> overwriters; // passes that write it, making the next version
    // Per mip (one entry for a buffer): the pass whose write this version holds there;
    // kInvalidId: the resource's initial content. A write covers only the mips it names,
    // so the other mips keep an older producer (a clear of mip 1 keeps mip 0's writer).
    std::vector<PassId> content;
    std::vector<uint8_t> overwritten; // per mip: whether the write of this version covers it

    // `content` keeps its size: trackContent() writes every entry of every version before
    // anything reads it, and a size that repeats from frame to frame costs no resize call.
    void reset() {
        producer = kInvalidId;
        readers.clear();
        overwriters.clear();
        overwritten.clear();
    }
};

struct GraphIndex {
    std::vector<std::vector<VersionUse>> versions; // [resource][version]
    std::vector<std::vector<PassId>> edges;        // dependencyEdges() of all passes
    std::vector<Extent> extents;                   // per texture, as created
    std::vector<uint32_t> mips;                    // per texture, as created
};

// The per-mip producers of one version (index.mips[resource] entries; kInvalidId: the
// resource's initial content). Phases outside validation read content only through this,
// so the index's layout can change without them.
inline const PassId* versionContent(const GraphIndex& index, ResourceId resource, uint32_t version) {
    return index.versions[resource][version].content.data();
}

// Name -> first id that used it, open addressing over views of the declarations' strings
// (no node per insert, unlike std::unordered_map). Valid while the declarations live.
class NameTable {
public:
    void reset(std::size_t names);
    // The id already holding `name`, or kInvalidId after recording `id` for it.
    uint32_t insert(std::string_view name, uint32_t id);

private:
    struct Slot {
        std::string_view key;
        uint32_t id = kInvalidId;
        uint32_t hash = 0; // compared before the names: equal-length names would cost a memcmp
    };
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
};

// Compact per-resource facts the phases after validation read instead of the 168-byte
// ResourceDecl (which a random access per access would pull into cache whole).
struct ResourceFacts {
    ResourceKind kind = ResourceKind::Texture;
    bool imported = false;
    bool hasHistory = false;
    bool isHistory = false; // historyOf != kInvalidId
    bool initialContent = false;
    bool output = false; // named by an OutputDecl
};

// Barrier-phase state (compile_barriers.cpp).
struct SyncState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED; // textures
    VkPipelineStageFlags2 writeStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;               // not yet made visible to everyone
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE; // ordered after the last write
    VkAccessFlags2 readAccess = VK_ACCESS_2_NONE;
};

struct MergedUse {
    VkPipelineStageFlags2 stage = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool write = false;
};

// One access of one texture mip by the pass being planned, keyed (state << 32 | resource):
// sorted by key, the uses come in (resource, mip) order, equal states adjacent.
struct SubresourceUse {
    uint64_t key = 0;
    const AccessInfo* info = nullptr;
};

// An attachment whose store op waits for the end of the plan: stored only if some kept
// pass other than its own reads what it wrote (`state`: the mip it writes).
struct PendingStore {
    uint32_t passIndex = 0; // into CompiledGraph::passes
    uint32_t attachment = 0;
    uint32_t state = 0;
    PassId producer = kInvalidId;
};

// Memory-phase state (compile_memory.cpp).
struct Slot {
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    bool free = false;
    bool merged = false;          // absorbed into its left neighbour: no longer a slot
    uint32_t ranges = kInvalidId; // its LastUser list (BlockState::ranges)
};

// A byte range and the resource that used it last: a node of a list sorted by begin.
struct LastUser {
    VkDeviceSize begin = 0;
    VkDeviceSize end = 0;
    ResourceId resource = kInvalidId;
    uint32_t next = kInvalidId;
};

struct BlockState {
    std::vector<Slot> slots;
    std::vector<uint64_t> freeMask; // bit i: slot i is free
    uint32_t freeCount = 0;
    VkDeviceSize end = 0;
    // Every byte range ever occupied -> its last resident, disjoint; one list per slot (the
    // ranges inside it), or one for the whole block (allRanges) when a resource has size 0.
    std::vector<LastUser> ranges;    // the nodes of those lists
    uint32_t freeRange = kInvalidId; // nodes no list holds
    uint32_t allRanges = kInvalidId;
    uint32_t typeBits = 0;

    void reset(uint32_t bits) {
        slots.clear();
        freeMask.clear();
        freeCount = 0;
        ranges.clear();
        freeRange = kInvalidId;
        allRanges = kInvalidId;
        end = 0;
        typeBits = bits;
    }
};

struct StageAccess {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 writes = 0;
};

// One transient resource as the memory plan reads it: everything its placement needs in
// one small record, in first-use order, instead of the ResourcePlan and a requirements table.
struct MemoryItem {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    uint32_t typeBits = 0;
    uint32_t firstUse = 0;
    uint32_t lastUse = 0;
    ResourceId resource = kInvalidId;
    uint32_t block = 0;
    uint32_t slot = 0;
    uint32_t nextRelease = kInvalidId; // the next item of the same lastUse bucket
};

struct Workspace {
    GraphIndex index;
    std::vector<ResourceFacts> facts;
    // Per texture: its format's facts, looked up once per resource instead of per access;
    // null for a format glint does not know (reported at the first access, as before).
    std::vector<const gpu::FormatInfo*> formats;
    // validate
    NameTable names;
    std::vector<uint32_t> versionCount;
    std::vector<uint32_t> indegree;
    std::vector<PassId> ready;
    std::vector<uint8_t> remaining;
    // edges, cull, order
    std::vector<PassId> nextWriter;
    std::vector<PassId> work;
    std::vector<uint8_t> kept;
    std::vector<std::vector<PassId>> orderEdges;
    // barriers: one state per buffer, one per mip of a texture, flat (offsets per resource)
    std::vector<uint32_t> stateOffset;
    std::vector<SyncState> states;
    uint32_t maxMips = 1; // states of the largest resource
    // Per state: the one pass whose content of that mip kept passes read, kInvalidId for
    // none, or kSeveralProducers with the (state, producer) pairs in readOverflow.
    std::vector<PassId> readProducer;
    std::vector<std::pair<uint32_t, PassId>> readOverflow;
    std::vector<PendingStore> pendingStores;
    std::vector<ResourceId> boundary;      // imported or history: states from outside the frame
    std::vector<SubresourceUse> imageUses; // sized to the largest pass so far, never shrunk
    std::vector<std::pair<ResourceId, MergedUse>> bufferUses;
    // memory (uses: filled by planLifetimes)
    std::vector<MemoryItem> gathered;    // transient resources in declaration order
    std::vector<MemoryItem> items;       // the same, stably sorted by first use
    std::vector<uint32_t> firstUseStart; // counting sort: first item of each first-use pass
    std::vector<uint32_t> releaseHead;   // per pass: the items whose last use it is (a list)
    std::vector<BlockState> blocks;
    std::vector<StageAccess> uses;
    std::vector<StageAccess> waits;
    // Per resource: 0 not an alias successor, 1 waits for earlier residents, 2 and a buffer
    // barrier at its first use already carries the wait.
    std::vector<uint8_t> aliasState;
};

// Resizes `rows` to `n` rows, each emptied but keeping its capacity.
template <class T> void resetRows(std::vector<std::vector<T>>& rows, std::size_t n) {
    if (rows.size() > n)
        rows.resize(n); // a smaller graph: the rows past it go (rare; sizes repeat frame to frame)
    for (auto& row : rows)
        row.clear();
    rows.resize(n);
}

} // namespace glint::graph::detail
