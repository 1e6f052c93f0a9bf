#pragma once
// Internal: the working storage of one GraphCompiler. Every phase's scratch lives here and
// keeps its capacity from one compile to the next, so a frame whose graph has the same
// shape as the last one compiles without touching the heap (issue 13). Each phase resets
// what it uses at its start: a compile that threw leaves nothing a later one depends on.
#include "graph/compiler.h"
#include "graph/detail/access_info.h"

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

// One record per declared access, in declaration order: pass p's records are
// index.accesses[index.passBegin[p] .. index.passBegin[p + 1]). validate() builds them once
// (for a graph that passes), so the later phases read 24 dense bytes per access instead of
// re-deriving kind, flags and mip range from AccessDecl, ResourceFacts and the mip counts.
enum AccessFlag : uint8_t {
    kAccessWrite = 1,        // isWrite(): makes version + 1
    kAccessNeedsContent = 2, // needsContent(): reads the content of `version`
    kAccessReadsContent = 4, // readsContent(): missing content is an error, not "keep what is there"
    kAccessTexture = 8,      // the resource is a texture (else a buffer)
    kAccessAttachment = 16,  // isAttachment()
    kAccessClear = 32,       // an attachment with a clear value
};

// Per resource, for validate()'s access loop (Workspace::resourceFlags).
enum ResourceFlag : uint8_t {
    kResourceTexture = 1,
    kResourceInitialContent = 2, // imported with content, or a history: content at version 0
    kResourceRoot = 4,           // imported or with history: a write to it keeps its pass
    kResourceUsageLimited = 8,   // an imported texture with known usage flags
};
enum MipMark : uint8_t { kMipCovered = 1, kMipMustExist = 2 };

// Bits of Workspace::allowedAccess: one per Access value.
inline constexpr uint16_t bit(Access a) {
    return static_cast<uint16_t>(1u << static_cast<unsigned>(a));
}
// An Access value past the enum: validFor() and the format checks let it through.
inline constexpr uint16_t kOtherAccess = 1u << 15;
inline constexpr uint16_t kAttachmentAccesses =
    bit(Access::ColorAttachment) | bit(Access::DepthAttachment) | bit(Access::DepthRead);
inline constexpr uint16_t kStorageAccesses =
    bit(Access::StorageRead) | bit(Access::StorageWrite) | bit(Access::StorageReadWrite);
inline constexpr uint16_t kBufferAccesses =
    kStorageAccesses | bit(Access::TransferSrc) | bit(Access::TransferDst) | bit(Access::UniformRead) |
    bit(Access::VertexRead) | bit(Access::IndexRead) | bit(Access::IndirectRead) | kOtherAccess;
static_assert(kAccessCount <= 15);

inline unsigned accessBit(Access a) {
    const auto v = static_cast<unsigned>(a);
    return v < kAccessCount ? v : 15;
}

struct AccessRecord {
    ResourceId resource;
    uint32_t version;  // as declared: the version read, or overwritten by a write
    uint32_t slot;     // (resource, version) in the per-version arrays: versionBase[resource] + version
    uint32_t mipBegin; // the mips named, resolved: [mipBegin, mipEnd), within the resource's
    uint32_t mipEnd;   // mips (empty when none; a buffer has mip 0 only)
    Access access;
    uint8_t passKind; // the pass's PassKind
    uint8_t flags;    // AccessFlag bits
    uint8_t unused = 0;
    PassKind pass() const { return static_cast<PassKind>(passKind); }
};
static_assert(sizeof(AccessRecord) == 24);

// Dependency edges, compressed rows: the passes after `from` are
// to[begin[from] .. begin[from + 1]), ascending, no duplicates.
struct EdgeLists {
    std::vector<uint32_t> begin; // passes + 1 entries
    std::vector<PassId> to;
    std::size_t rows() const { return begin.empty() ? 0 : begin.size() - 1; }
    const PassId* rowBegin(PassId from) const { return to.data() + begin[from]; }
    const PassId* rowEnd(PassId from) const { return to.data() + begin[from + 1]; }
    void clear() {
        begin.clear();
        to.clear();
    }
    bool operator==(const EdgeLists&) const = default;
};

// What validate() knows about a graph that passed, in flat arrays that keep their capacity
// from frame to frame (no vector per resource or version). A version's arrays are indexed
// by its slot, versionBase[resource] + version.
struct GraphIndex {
    std::vector<Extent> extents; // per texture, as created
    std::vector<uint32_t> mips;  // per resource, as created (1 for a buffer)
    std::vector<uint32_t>
        versionBase; // per resource + 1: resource r's slots are [versionBase[r], versionBase[r + 1])
    std::vector<PassId> producer; // per slot: the pass whose write made the version; kInvalidId: none
    // Per slot: where the version's per-mip producers start in `content` (mips[resource]
    // entries; kInvalidId: the resource's initial content). A write covers only the mips it
    // names, so the other mips keep an older producer (a clear of mip 1 keeps mip 0's writer).
    std::vector<uint32_t> contentBegin;
    std::vector<PassId> content;
    std::vector<AccessRecord> accesses;
    std::vector<uint32_t> passBegin; // per pass + 1
    // Per pass: never culled (a declared side effect, or a write to an import or a history).
    std::vector<uint8_t> passRoot;
    // Whether every dependency edge goes from an earlier-declared pass to a later one. Then
    // the graph has no cycle and declaration order is the execution order of the survivors,
    // so `edges` is not built (dependencyEdges() builds it on demand).
    bool forward = true;
    EdgeLists edges; // dependencyEdges() of all passes, only when !forward
};

// The per-mip producers of one version (index.mips[resource] entries; kInvalidId: the
// resource's initial content). Phases outside validation read content only through this,
// so the index's layout can change without them.
inline const PassId* versionContent(const GraphIndex& index, ResourceId resource, uint32_t version) {
    return index.content.data() + index.contentBegin[index.versionBase[resource] + version];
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
        uint32_t hash = 0;       // compared before the names: equal-length names would cost a memcmp
        uint32_t generation = 0; // the slot is empty unless it matches generation_
    };
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
    // reset() of a table of the same size only bumps this (no pass over the slots).
    uint32_t generation_ = 0;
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
    uint32_t sizeClass = 0;       // index of `size` in BlockState::classSize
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
    // Free slots by size (memory_free_slots.h): classSize holds every size a slot of this
    // block has had, each once, sorted while there are at most 64; bit i of word w of class
    // c, classFree[c * words + w], says slot 64 w + i is free and of that size.
    std::vector<VkDeviceSize> classSize;
    std::vector<uint64_t> classFree;
    std::vector<uint64_t> freeMask; // bit i of word w: slot 64 w + i is free, whatever its size
    uint32_t words = 0;             // 64-slot words per bit set
    uint32_t freeCount = 0;
    uint64_t classHasFree = 0; // bit c: class c has a free slot (while the classes are sorted)
    // Bit i of word w: slot 64 w + i starts at a multiple of alignedFor (0: not computed yet).
    std::vector<uint64_t> alignedMask;
    VkDeviceSize alignedFor = 0;
    uint32_t unaligned = 0; // slots whose offset is not a multiple of alignedFor
    VkDeviceSize end = 0;
    // Every byte range ever occupied -> its last resident, disjoint; one list per slot (the
    // ranges inside it), or one for the whole block (allRanges) when a resource has size 0.
    std::vector<LastUser> ranges;    // the nodes of those lists
    uint32_t freeRange = kInvalidId; // nodes no list holds
    uint32_t allRanges = kInvalidId;
    uint32_t typeBits = 0;

    void reset(uint32_t bits) {
        slots.clear();
        classSize.clear();
        classFree.clear();
        freeMask.clear();
        words = 0;
        freeCount = 0;
        classHasFree = 0;
        alignedMask.clear();
        alignedFor = 0;
        unaligned = 0;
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
    bool buffer = false;
};

inline constexpr uint8_t kPassSingleUse = 1; // Workspace::passShape

// Lifetimes-phase state (compile_lifetimes.cpp): one resource's uses so far, 32 bytes, so the
// random access per access touches half a cache line instead of a 100-byte ResourcePlan,
// which is written once per resource at the end.
struct LifetimeState {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 writes = 0;
    uint64_t usage = 0; // image usage flags | buffer usage flags << 32: one OR for both
    // The smallest execution index that touches it, or the smallest pass id when
    // Workspace::lifetimesTraced (a forward graph runs its kept passes in id order).
    uint32_t firstUse = kInvalidId;
    uint32_t endUse = 0; // 1 + the largest one (0: unused, so endUse - 1 is kInvalidId)
};

struct Workspace {
    GraphIndex index;
    std::vector<ResourceFacts> facts;
    // Per texture: its format's facts, looked up once per resource instead of per access;
    // null for a format glint does not know (reported at the first access, as before).
    std::vector<const gpu::FormatInfo*> formats;
    // validate
    NameTable names; // pass names
    // checkPassNames(): the pass names of the last compile whose names were all different,
    // back to back (pass p's end at passNameEnd[p]). Frames repeat their names: the same
    // sequence again is unique again, proven by comparing bytes in order (in validate()'s
    // access walk), not by hashing.
    std::vector<char> passNameBytes;
    std::vector<uint32_t> passNameEnd;
    bool passNamesUnique = false;
    NameTable historyNames;       // history names
    std::size_t histories = 0;    // resources with a history
    bool undefinedImport = false; // an imported texture with content in layout UNDEFINED
    // Per resource, the usage an imported image was created with (0: any).
    std::vector<VkImageUsageFlags> importUsage;
    // validate's access loop (compile_validate.cpp): per resource, everything an access
    // reads about it in one 16-byte record, one load instead of one per array.
    struct AccessTarget {
        uint32_t versionBase = 0; // index.versionBase[r] (layoutVersions())
        uint32_t versions = 0;    // its slots: versionBase[r + 1] - versionBase[r]
        uint32_t mips = 0;        // index.mips[r] (indexResources())
        uint16_t allowed = 0;     // the accesses its format, kind and import allow (bit = Access
                                  // value, bit 15 for values past the enum)
        uint8_t flags = 0;        // resourceFlags[r]
        uint8_t unused = 0;
    };
    std::vector<AccessTarget> targets;
    std::vector<uint8_t> resourceFlags; // per resource: ResourceFlag bits, the facts the access loop needs
    std::vector<PassId> lastPassOf;     // per resource: the last pass that named it
    // The slot layout (index.versionBase, contentBegin) of the last compile, reused while
    // the mips and every resource's version count stay the same. indexResources() clears it
    // when it changes a resource's mips or the resource count.
    bool layoutValid = false;
    uint32_t layoutContentSize = 0;
    // validate, indexResources() (compile_resources.cpp): per resource, the texture
    // description its per-resource entries above were computed from, when it is a plain
    // transient texture (not imported, no history link): 1 + its index in textureClasses,
    // the distinct descriptions at keyExtent; 0: none. A declaration equal to its class
    // leaves those entries as they are. Two bytes per resource instead of the 36-byte
    // description: at 10,000 passes the walk streams this array next to the declarations.
    std::vector<uint16_t> resourceClass;
    std::vector<TextureDesc> textureClasses;
    std::vector<uint16_t> classSlots; // open addressing over textureClasses: 1 + index, 0 empty
    Extent keyExtent;                 // the output extent of textureClasses
    bool classesValid = false;        // false: keyExtent and the classes not set yet
    std::vector<ResourceId> marked;   // the resources validate() set facts[].output on
    // Per content entry (version, mip): kMipCovered, the write of that version covers the
    // mip; kMipMustExist, a pass reads it and missing content is an error.
    std::vector<uint8_t> mipMarks;
    std::vector<uint32_t> lastReader; // per slot: 1 + the last pass that needs its content; 0: none
    std::vector<uint32_t> indegree;
    std::vector<PassId> ready;
    std::vector<uint8_t> remaining;
    // edges, cull, order
    std::vector<std::pair<PassId, PassId>> edgePairs;
    std::vector<PassId> nextWriter;   // per slot: the producer of the next version that has one
    std::vector<PassId> nextSurvivor; // the same among the passes that survive culling
    std::vector<PassId> work;
    std::vector<uint8_t> kept; // cull: one byte per pass at kept[1 + p], kept[0] spare
    uint32_t keptCount = 0;    // cull: the passes it kept, for order()
    EdgeLists orderEdges;      // only when !index.forward
    // order(): the kept passes in execution order. planBarriers writes each into its
    // PassPlan as it starts that pass, so a PassPlan is written once per compile (at
    // 10,000 passes they are 1 MB, out of the L2 by the time the barriers come).
    std::vector<PassId> executionOrder;
    // barriers: one state per buffer, one per mip of a texture, flat (offsets per resource,
    // laid out by planLifetimes)
    std::vector<uint32_t> stateOffset;
    std::vector<SyncState> states;
    uint32_t maxMips = 1; // states of the largest resource
    // Per state: the one pass whose content of that mip kept passes read, kInvalidId for
    // none, or kSeveralProducers with the (state, producer) pairs in readOverflow.
    std::vector<PassId> readProducer;
    std::vector<std::pair<uint32_t, PassId>> readOverflow;
    std::vector<PendingStore> pendingStores;
    std::vector<ResourceId> boundary;      // imported or history (listed by planLifetimes)
    std::vector<SubresourceUse> imageUses; // sized to the largest pass so far, never shrunk
    std::vector<std::pair<ResourceId, MergedUse>> bufferUses;
    // lifetimes (compile_lifetimes.cpp)
    // Per pass p at execIndex[p + 1]: its index in CompiledGraph::passes (kInvalidId: culled);
    // execIndex[0] is kInvalidId, so a LifetimeState that holds pass ids maps to execution
    // indices without a test for "unused". cull() fills it for a forward graph (order()
    // reads it too), planLifetimes otherwise.
    std::vector<uint32_t> execIndex;
    std::vector<LifetimeState> lifetimes; // per resource
    bool lifetimesClean = false;          // every entry as new (a compile completed the lifetimes)
    // cull() walked the accesses of a forward graph and filled `lifetimes` and passShape on
    // the way (traceForward): the states hold pass ids, not execution indices.
    bool lifetimesTraced = false;
    // Per kept pass (by PassId), what the barrier plan needs of it in one byte instead of its
    // 72-byte PassDecl: kPassSingleUse if it names each resource once, every one a texture or
    // a buffer (then no merging of equal subresources), and its kind << 1, clamped to
    // kPassKindCount for a hand-built kind past the enum.
    std::vector<uint8_t> passShape;
    // memory (uses: filled by planLifetimes)
    std::vector<MemoryItem> items;       // transient resources by first use, ties in declaration order
    std::vector<MemoryItem> sortedItems; // the counting sort's output, swapped with items
    std::vector<uint32_t> firstUseStart; // counting sort: first item of each first-use pass
    std::vector<uint32_t> releaseHead;   // per pass: the items whose last use it is (a list)
    std::vector<BlockState> blocks;
    std::vector<StageAccess> uses;
    std::vector<StageAccess> waits; // per resource: empty unless an alias successor
    // Per buffer: 0 not an alias successor, 1 waits for earlier residents, 2 and a buffer
    // barrier at its first use already carries the wait (textures: always 0).
    std::vector<uint8_t> aliasState;
    std::vector<ResourceId> aliasedBuffers; // the buffers of aliasState 1, in first-use order
};

} // namespace glint::graph::detail
