// Property test over random DAGs: whatever the graph, the plan must never read before
// a write, never keep two resources alive in the same memory at once, always have the
// layout an access needs, and make every write visible before it is read.
#include "graph/access_info.h"
#include "graph/compile_phases.h"
#include "graph_fixtures.h"

#include <map>
#include <random>

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::noop;

namespace {

RenderGraph randomGraph(uint32_t seed) {
    std::mt19937 rng(seed);
    auto pick = [&](uint32_t n) { return static_cast<uint32_t>(rng() % n); };
    RenderGraph g({64, 48});
    std::vector<TextureHandle> latest;
    std::vector<bool> written;
    const uint32_t resourceCount = 3 + pick(10);
    for (uint32_t i = 0; i < resourceCount; ++i) {
        const bool pyramid = pick(5) == 0;
        const VkFormat format = pick(2) ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R32_SFLOAT;
        const float scale = pick(3) == 0 ? 0.5f : 1.0f;
        latest.push_back(g.createTexture(
            "r" + std::to_string(i), {format, TextureSize::relative(scale, scale), pyramid ? kAllMips : 1u}));
        written.push_back(false);
    }
    const uint32_t passCount = 4 + pick(20);
    for (uint32_t p = 0; p < passCount; ++p) {
        const bool graphics = pick(3) == 0;
        const uint32_t target = pick(resourceCount);
        const bool sideEffect = pick(6) == 0;
        g.addPass(
            "p" + std::to_string(p), graphics ? PassKind::Graphics : PassKind::Compute,
            [&](PassBuilder& b) {
                std::vector<uint32_t> reads;
                for (uint32_t k = pick(4); k > 0; --k) {
                    const uint32_t r = pick(resourceCount);
                    if (written[r] && r != target && std::find(reads.begin(), reads.end(), r) == reads.end())
                        reads.push_back(r);
                }
                for (uint32_t r : reads)
                    b.sample(latest[r]);
                const uint32_t mips = glint::graph::textureMips(g.desc(), g.desc().resources[target]);
                // An attachment writes one mip; sampling the whole pyramid afterwards would
                // read mips nothing wrote, which the compiler rejects.
                if (graphics && mips == 1) {
                    latest[target] = b.colorAttachment(latest[target],
                                                       pick(2) ? std::optional(ClearValue{}) : std::nullopt);
                } else if (mips > 1 && written[target] && pick(2)) {
                    const uint32_t mip = 1 + pick(mips - 1);
                    b.readStorage(latest[target], SubresourceRange::mip(mip - 1));
                    latest[target] = b.writeStorage(latest[target], SubresourceRange::mip(mip));
                } else {
                    latest[target] = b.writeStorage(latest[target]);
                }
                written[target] = true;
                if (sideEffect)
                    b.sideEffect();
            },
            noop);
    }
    for (uint32_t r = 0; r < resourceCount; ++r)
        if (written[r] && pick(3) == 0)
            g.markOutput(latest[r]);
    return g;
}

struct SubState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 pendingWriteStage = 0;
    VkPipelineStageFlags2 visibleTo = 0;
};

void checkPlan(const RenderGraph& g, const CompiledGraph& c, uint32_t seed) {
    const GraphDesc& d = g.desc();
    SCOPED_TRACE("seed " + std::to_string(seed));
    // (1) Every version a kept pass needs was produced by a pass that ran before it.
    std::map<std::pair<ResourceId, uint32_t>, uint32_t> producedAt;
    for (uint32_t i = 0; i < c.passes.size(); ++i) {
        for (const AccessDecl& a : d.passes[c.passes[i].pass].accesses) {
            // Version-level only for true reads: a single-mip write of an older version may be
            // culled when nobody reads that mip (content is tracked per mip).
            if (glint::graph::detail::readsContent(a) && a.version > 0 && a.range.mipCount == kAllMips &&
                c.resources[a.resource].mipLevels == 1) {
                auto it = producedAt.find({a.resource, a.version});
                ASSERT_NE(it, producedAt.end()) << d.passes[c.passes[i].pass].name << " reads " << a.resource
                                                << " v" << a.version << " before it is written";
            }
        }
        for (const AccessDecl& a : d.passes[c.passes[i].pass].accesses)
            if (isWrite(a.access))
                producedAt[{a.resource, a.version + 1}] = i;
    }
    // (2) No two resources share bytes while both are alive.
    for (ResourceId a = 0; a < d.resources.size(); ++a)
        for (ResourceId b = a + 1; b < d.resources.size(); ++b) {
            const ResourcePlan& pa = c.resources[a];
            const ResourcePlan& pb = c.resources[b];
            if (pa.memoryBlock == kInvalidId || pa.memoryBlock != pb.memoryBlock)
                continue;
            const bool bytes = pa.memoryOffset < pb.memoryOffset + pb.memorySize &&
                               pb.memoryOffset < pa.memoryOffset + pa.memorySize;
            const bool time = pa.firstUse <= pb.lastUse && pb.firstUse <= pa.lastUse;
            ASSERT_FALSE(bytes && time) << d.resources[a].name << " and " << d.resources[b].name;
        }
    // (3) Layouts and visibility, simulated through the barriers.
    std::vector<std::vector<SubState>> state(d.resources.size());
    for (ResourceId r = 0; r < d.resources.size(); ++r)
        state[r].resize(c.resources[r].mipLevels);
    for (const PassPlan& plan : c.passes) {
        for (const ImageBarrier& b : plan.barriers.images)
            for (uint32_t m = b.baseMip; m < b.baseMip + b.mipCount; ++m) {
                SubState& s = state[b.resource][m];
                ASSERT_TRUE(b.oldLayout == s.layout || b.oldLayout == VK_IMAGE_LAYOUT_UNDEFINED)
                    << "barrier old layout does not match for " << d.resources[b.resource].name;
                s.layout = b.newLayout;
                if ((b.srcStage & s.pendingWriteStage) == s.pendingWriteStage)
                    s.visibleTo |= b.dstStage;
            }
        const PassDecl& pass = d.passes[plan.pass];
        for (const AccessDecl& a : pass.accesses) {
            const AccessInfo info = accessInfo(a.access, pass.kind, ResourceKind::Texture);
            const uint32_t end = a.range.mipCount == kAllMips ? c.resources[a.resource].mipLevels
                                                              : a.range.baseMip + a.range.mipCount;
            for (uint32_t m = a.range.baseMip; m < end; ++m) {
                SubState& s = state[a.resource][m];
                ASSERT_EQ(s.layout, info.layout)
                    << pass.name << " " << d.resources[a.resource].name << " mip " << m;
                if (!info.write && s.pendingWriteStage) {
                    ASSERT_EQ(s.visibleTo & info.stage, info.stage)
                        << pass.name << " reads " << d.resources[a.resource].name
                        << " before the write is visible";
                }
            }
        }
        for (const AccessDecl& a : pass.accesses)
            if (isWrite(a.access)) {
                const AccessInfo info = accessInfo(a.access, pass.kind, ResourceKind::Texture);
                const uint32_t end = a.range.mipCount == kAllMips ? c.resources[a.resource].mipLevels
                                                                  : a.range.baseMip + a.range.mipCount;
                for (uint32_t m = a.range.baseMip; m < end; ++m)
                    state[a.resource][m] = {info.layout, info.stage, 0};
            }
    }
}

} // namespace

TEST(GraphProperty, RandomGraphsGiveSafePlans) {
    uint32_t graphsWithCulling = 0, graphsWithAliasing = 0;
    for (uint32_t seed = 1; seed <= 400; ++seed) {
        const RenderGraph g = randomGraph(seed);
        for (bool aliasing : {true, false}) {
            const CompiledGraph c = compile(g, aliasing);
            checkPlan(g, c, seed);
            if (::testing::Test::HasFatalFailure())
                return;
            if (aliasing) {
                graphsWithCulling += c.passes.size() < g.desc().passes.size();
                graphsWithAliasing += c.memory.bytesWithAliasing < c.memory.bytesWithoutAliasing;
                EXPECT_LE(c.memory.bytesWithAliasing, c.memory.bytesWithoutAliasing);
            } else {
                EXPECT_EQ(c.memory.bytesWithAliasing, c.memory.bytesWithoutAliasing);
            }
        }
    }
    // The generator must exercise what the properties are about.
    EXPECT_GT(graphsWithCulling, 50u);
    EXPECT_GT(graphsWithAliasing, 50u);
}
