#version 460
// The whole Hi-Z pyramid in one dispatch (the idea of AMD's single-pass downsampler, with
// glint's exact reduction rule). Level j's texel p is the minimum of level j-1's texels
// 2p .. 2p+1, or 2p .. 2p+2 along an axis where level j-1 is odd (see hiz_reduce.comp),
// clamped to the level. Because the 3-texel rule makes footprints of neighbouring texels
// overlap, a workgroup cannot reduce its own 64x64 tile alone: it reduces a region that
// is wider than its tile by exactly the overlap its tile's texels need (computed per
// level from the level sizes; none at all where every level is even), and writes only
// its tile. Levels 1..6 live in shared memory; the last workgroup to finish (an atomic
// counter) reduces levels 7 and up from level 6 in memory, so every level comes out of
// the same rule and the result is bit for bit the one of the per-level passes.
layout(local_size_x = 256) in;
// Reversed-Z input: the pyramid stores 1 - depth, the standard convention (as hiz_copy.comp).
layout(constant_id = 0) const bool kReversedDepth = false;

const int kMaxLevels = 16; // 32768 texels, the largest maxImageDimension2D of any device
const int kTile = 64;      // level-0 texels per side of a workgroup's tile
const int kSharedLevels = 6;

layout(set = 0, binding = 0) uniform sampler2D depthTexture;
layout(set = 0, binding = 1, r32f) uniform coherent image2D levels[kMaxLevels];
layout(set = 0, binding = 2) coherent buffer Counter {
    uint finishedGroups;
};
layout(push_constant) uniform Params {
    ivec2 size0;    // level 0 = the depth buffer's size
    int levelCount; // levels of the pyramid
    uint groupCount;
}
params;

// Level j at the odd positions (1, 3, 5) in A, even positions (2, 4, 6) in B.
shared float regionA[64 * 64];
shared float regionB[32 * 32];
shared bool isLastGroup;

float depthAt(ivec2 p) {
    const float depth = texelFetch(depthTexture, p, 0).r;
    return kReversedDepth ? 1.0 - depth : depth;
}

ivec2 levelSize(int j) {
    return max(params.size0 >> j, ivec2(1));
}

// Level j-1 texels a level-j texel takes along each axis: 2, or 3 where level j-1 is odd.
ivec2 footprint(int j) {
    return ivec2(2) + (levelSize(j - 1) & ivec2(1));
}

float loadShared(int level, ivec2 r) {
    return (level & 1) == 1 ? regionA[r.y * 64 + r.x] : regionB[r.y * 32 + r.x];
}

void storeShared(int level, ivec2 r, float v) {
    if ((level & 1) == 1)
        regionA[r.y * 64 + r.x] = v;
    else
        regionB[r.y * 32 + r.x] = v;
}

// Storage images of an array indexed by a loop variable would need the device feature
// shaderStorageImageArrayDynamicIndexing; constant indices need nothing.
#define LEVEL_CASES(X) X(0) X(1) X(2) X(3) X(4) X(5) X(6) X(7) X(8) X(9) X(10) X(11) X(12) X(13) X(14) X(15)
void storeLevel(int j, ivec2 p, float v) {
#define STORE_CASE(i)                                                                               \
    case i:                                                                                         \
        imageStore(levels[i], p, vec4(v));                                                          \
        break;
    switch (j) { LEVEL_CASES(STORE_CASE) }
}

float loadLevel(int j, ivec2 p) {
#define LOAD_CASE(i)                                                                                \
    case i:                                                                                         \
        return imageLoad(levels[i], p).r;
    switch (j) { LEVEL_CASES(LOAD_CASE) }
    return 1.0;
}

void main() {
    const int lid = int(gl_LocalInvocationIndex);
    const ivec2 group = ivec2(gl_WorkGroupID.xy);
    const int topShared = min(kSharedLevels, params.levelCount - 1);

    // Texels of level j this group must get exactly right, per axis: its tile at the top
    // shared level, then twice that (plus one where the 3-texel rule applies) per level down.
    ivec2 needed[kSharedLevels + 1];
    needed[topShared] = ivec2(kTile >> topShared);
    for (int j = topShared; j > 1; --j)
        needed[j - 1] = 2 * needed[j] + footprint(j) - 2;

    // Level 0: the copy of this group's tile of the depth buffer.
    const ivec2 origin0 = group * kTile;
    for (int i = lid; i < kTile * kTile; i += 256) {
        const ivec2 p = origin0 + ivec2(i % kTile, i / kTile);
        if (all(lessThan(p, params.size0)))
            storeLevel(0, p, depthAt(p));
    }
    if (topShared < 1)
        return;

    // Levels 1..topShared in shared memory; each writes the part of its region that is
    // this group's tile.
    for (int j = 1; j <= topShared; ++j) {
        const ivec2 origin = group * (kTile >> j);
        const ivec2 below = levelSize(j - 1);
        const ivec2 count = min(needed[j], levelSize(j) - origin);
        const ivec2 taps = footprint(j);
        for (int i = lid; i < count.x * count.y; i += 256) {
            const ivec2 r = ivec2(i % count.x, i / count.x);
            const ivec2 p = origin + r;
            float m = 1.0;
            for (int y = 0; y < taps.y; ++y)
                for (int x = 0; x < taps.x; ++x) {
                    const ivec2 q = min(2 * p + ivec2(x, y), below - 1);
                    m = min(m, j == 1 ? depthAt(q) : loadShared(j - 1, q - 2 * origin));
                }
            storeShared(j, r, m);
            if (all(lessThan(r, ivec2(kTile >> j))))
                storeLevel(j, p, m);
        }
        barrier();
    }
    if (params.levelCount - 1 <= kSharedLevels)
        return;

    // The last group to get here reduces the remaining levels: all of level 6 is written.
    memoryBarrierImage();
    barrier();
    if (lid == 0)
        isLastGroup = atomicAdd(finishedGroups, 1u) == params.groupCount - 1u;
    barrier();
    if (!isLastGroup)
        return;
    memoryBarrier();
    for (int j = kSharedLevels + 1; j < params.levelCount; ++j) {
        const ivec2 size = levelSize(j);
        const ivec2 below = levelSize(j - 1);
        const ivec2 taps = footprint(j);
        for (int i = lid; i < size.x * size.y; i += 256) {
            const ivec2 p = ivec2(i % size.x, i / size.x);
            float m = 1.0;
            for (int y = 0; y < taps.y; ++y)
                for (int x = 0; x < taps.x; ++x)
                    m = min(m, loadLevel(j - 1, min(2 * p + ivec2(x, y), below - 1)));
            storeLevel(j, p, m);
        }
        memoryBarrierImage();
        barrier();
    }
}
