// PlanSnapshot (issue 13): the executor reuses a plan while a frame's declarations equal
// the last compiled frame's, so the comparison must fail whenever anything the plan
// depends on changes. Every field of every declaration is changed, one at a time, on a
// graph with textures, a buffer, an import, a history pair, clears and mip ranges; each
// change must defeat reuse. (plan_snapshot.cpp's static_asserts on the declaration sizes
// and field lists make a new field fail the build until it is compared and listed here.)
#include "graph/detail/plan_snapshot.h"

#include <cstring>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace glint::graph;

namespace {

GraphDesc baseGraph() {
    GraphDesc d;
    d.outputExtent = {64, 32};
    ResourceDecl color;
    color.name = "color";
    color.texture.mipLevels = 2;
    ResourceDecl buffer;
    buffer.name = "stats";
    buffer.kind = ResourceKind::Buffer;
    buffer.buffer.size = 256;
    ResourceDecl imported;
    imported.name = "target";
    imported.imported = true;
    imported.importedExtent = {64, 32};
    imported.importedState.initialLayout = VK_IMAGE_LAYOUT_GENERAL;
    imported.importedImageUsage = VK_IMAGE_USAGE_STORAGE_BIT;
    ResourceDecl current;
    current.name = "history";
    current.hasHistory = true;
    ResourceDecl previous;
    previous.name = "history.previous";
    previous.historyOf = 3;
    d.resources = {color, buffer, imported, current, previous};
    PassDecl draw;
    draw.name = "draw";
    draw.kind = PassKind::Graphics;
    draw.accesses.push_back(
        {0, 0, Access::ColorAttachment, SubresourceRange::mip(0), ClearValue::rgba(1, 2, 3, 4)});
    PassDecl compute;
    compute.name = "compute";
    compute.accesses.push_back({0, 1, Access::SampledRead, SubresourceRange::mip(0), {}});
    compute.accesses.push_back({1, 0, Access::StorageWrite, {}, {}});
    compute.accesses.push_back({2, 0, Access::StorageWrite, {}, {}});
    compute.accesses.push_back({4, 0, Access::SampledRead, {}, {}});
    compute.accesses.push_back({3, 0, Access::StorageWrite, {}, {}});
    d.passes = {draw, compute};
    d.outputs = {{1}};
    return d;
}

struct Mutation {
    std::string field;
    std::function<void(GraphDesc&, CompileOptions&)> apply;
};

std::vector<Mutation> mutations() {
    std::vector<Mutation> m;
    auto res = [&](const std::string& field, std::function<void(ResourceDecl&)> f) {
        for (ResourceId r = 0; r < 5; ++r)
            m.push_back({"resources[" + std::to_string(r) + "]." + field,
                         [r, f](GraphDesc& d, CompileOptions&) { f(d.resources[r]); }});
    };
    res("name", [](ResourceDecl& r) { r.name += "x"; });
    res("kind", [](ResourceDecl& r) {
        r.kind = r.kind == ResourceKind::Texture ? ResourceKind::Buffer : ResourceKind::Texture;
    });
    res("texture.format", [](ResourceDecl& r) { r.texture.format = VK_FORMAT_R16G16B16A16_SFLOAT; });
    res("texture.size.mode", [](ResourceDecl& r) { r.texture.size.mode = TextureSize::Mode::Absolute; });
    res("texture.size.width", [](ResourceDecl& r) { r.texture.size.width += 1; });
    res("texture.size.height", [](ResourceDecl& r) { r.texture.size.height += 1; });
    res("texture.size.scaleX", [](ResourceDecl& r) { r.texture.size.scaleX = 0.5f; });
    res("texture.size.scaleY", [](ResourceDecl& r) { r.texture.size.scaleY = 0.5f; });
    res("texture.mipLevels", [](ResourceDecl& r) { r.texture.mipLevels += 1; });
    res("texture.layers", [](ResourceDecl& r) { r.texture.layers += 1; });
    res("buffer.size", [](ResourceDecl& r) { r.buffer.size += 16; });
    res("imported", [](ResourceDecl& r) { r.imported = !r.imported; });
    res("importedState.initialLayout",
        [](ResourceDecl& r) { r.importedState.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL; });
    res("importedState.initialStage",
        [](ResourceDecl& r) { r.importedState.initialStage = VK_PIPELINE_STAGE_2_HOST_BIT; });
    res("importedState.initialAccess",
        [](ResourceDecl& r) { r.importedState.initialAccess = VK_ACCESS_2_HOST_WRITE_BIT; });
    res("importedState.finalLayout",
        [](ResourceDecl& r) { r.importedState.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; });
    res("importedState.finalStage",
        [](ResourceDecl& r) { r.importedState.finalStage = VK_PIPELINE_STAGE_2_HOST_BIT; });
    res("importedState.finalAccess",
        [](ResourceDecl& r) { r.importedState.finalAccess = VK_ACCESS_2_HOST_READ_BIT; });
    res("importedState.hasContent",
        [](ResourceDecl& r) { r.importedState.hasContent = !r.importedState.hasContent; });
    res("importedExtent.width", [](ResourceDecl& r) { r.importedExtent.width += 1; });
    res("importedExtent.height", [](ResourceDecl& r) { r.importedExtent.height += 1; });
    res("importedMips", [](ResourceDecl& r) { r.importedMips += 1; });
    res("importedImageUsage", [](ResourceDecl& r) { r.importedImageUsage ^= VK_IMAGE_USAGE_SAMPLED_BIT; });
    res("historyOf", [](ResourceDecl& r) { r.historyOf = r.historyOf == kInvalidId ? 0 : kInvalidId; });
    res("hasHistory", [](ResourceDecl& r) { r.hasHistory = !r.hasHistory; });
    res("historyLayout", [](ResourceDecl& r) { r.historyLayout = VK_IMAGE_LAYOUT_GENERAL; });

    const GraphDesc base = baseGraph();
    for (PassId p = 0; p < base.passes.size(); ++p) {
        auto pass = [&](const std::string& field, std::function<void(PassDecl&)> f) {
            m.push_back({"passes[" + std::to_string(p) + "]." + field,
                         [p, f](GraphDesc& d, CompileOptions&) { f(d.passes[p]); }});
        };
        pass("name", [](PassDecl& x) { x.name += "x"; });
        pass("kind", [](PassDecl& x) { x.kind = PassKind::Transfer; });
        pass("sideEffect", [](PassDecl& x) { x.sideEffect = !x.sideEffect; });
        pass("accesses (one more)", [](PassDecl& x) { x.accesses.push_back(x.accesses.front()); });
        pass("accesses (one fewer)", [](PassDecl& x) { x.accesses.pop_back(); });
        for (std::size_t a = 0; a < base.passes[p].accesses.size(); ++a) {
            auto access = [&](const std::string& field, std::function<void(AccessDecl&)> f) {
                pass("accesses[" + std::to_string(a) + "]." + field,
                     [a, f](PassDecl& x) { f(x.accesses[a]); });
            };
            access("resource", [](AccessDecl& x) { x.resource ^= 1; });
            access("version", [](AccessDecl& x) { x.version += 1; });
            access("access", [](AccessDecl& x) {
                x.access = x.access == Access::StorageRead ? Access::StorageWrite : Access::StorageRead;
            });
            access("range.baseMip", [](AccessDecl& x) { x.range.baseMip += 1; });
            access("range.mipCount", [](AccessDecl& x) { x.range.mipCount = x.range.mipCount == 1 ? 2 : 1; });
            access("clear (presence)", [](AccessDecl& x) {
                if (x.clear)
                    x.clear.reset();
                else
                    x.clear = ClearValue{};
            });
            if (base.passes[p].accesses[a].clear) {
                for (int c = 0; c < 4; ++c)
                    access("clear.color[" + std::to_string(c) + "]",
                           [c](AccessDecl& x) { x.clear->color[c] += 0.25f; });
                access("clear.depth", [](AccessDecl& x) { x.clear->depth = 0.5f; });
            }
        }
    }
    m.push_back({"outputs[0].resource", [](GraphDesc& d, CompileOptions&) { d.outputs[0].resource = 0; }});
    m.push_back({"outputs (one more)", [](GraphDesc& d, CompileOptions&) { d.outputs.push_back({0}); }});
    m.push_back({"outputExtent.width", [](GraphDesc& d, CompileOptions&) { d.outputExtent.width += 1; }});
    m.push_back({"outputExtent.height", [](GraphDesc& d, CompileOptions&) { d.outputExtent.height += 1; }});
    m.push_back({"options.aliasing", [](GraphDesc&, CompileOptions& o) { o.aliasing = !o.aliasing; }});
    return m;
}

bool reusable(const GraphDesc& saved, const CompileOptions& savedOptions, const GraphDesc& now,
              const CompileOptions& nowOptions) {
    PlanSnapshot snapshot;
    snapshot.save(saved, savedOptions);
    return snapshot.matches(now, nowOptions);
}

} // namespace

TEST(PlanSnapshot, EqualDeclarationsMatch) {
    EXPECT_TRUE(reusable(baseGraph(), {}, baseGraph(), {}));
    PlanSnapshot snapshot;
    EXPECT_FALSE(snapshot.matches(baseGraph(), {})) << "nothing saved yet";
    snapshot.save(baseGraph(), {});
    EXPECT_TRUE(snapshot.matches(baseGraph(), {}));
    snapshot.forget();
    EXPECT_FALSE(snapshot.matches(baseGraph(), {}));
}

TEST(PlanSnapshot, ChangingAnyOneFieldOfAnyDeclarationDefeatsReuse) {
    const std::vector<Mutation> all = mutations();
    for (const Mutation& m : all) {
        GraphDesc d = baseGraph();
        CompileOptions o;
        m.apply(d, o);
        EXPECT_FALSE(reusable(baseGraph(), {}, d, o)) << m.field << " changed, the plan was still reused";
        EXPECT_FALSE(reusable(d, o, baseGraph(), {}))
            << m.field << " changed back, the plan was still reused";
        EXPECT_TRUE(reusable(d, o, d, o)) << m.field;
    }
    // 26 fields x 5 resources, 5 pass-level changes x 2 passes, 6 fields x 6 accesses, the 5 of
    // the one clear value, 5 of the graph and options.
    EXPECT_EQ(all.size(), 26u * 5 + 5 * 2 + 6 * 6 + 5 + 5);
}

// Names move between neighbouring fields; long names (kept apart) and short ones differ
// in any one byte.
TEST(PlanSnapshot, NamesAreComparedByteForByte) {
    GraphDesc a = baseGraph(), b = baseGraph();
    a.passes[0].name = "ab";
    a.passes[1].name = "c";
    b.passes[0].name = "a";
    b.passes[1].name = "bc";
    EXPECT_FALSE(reusable(a, {}, b, {}));
    for (const std::string name :
         {"", "a", "abc", "abcdefg", "abcdefghijklmnop", "a long name of 27 bytes..."}) {
        for (std::size_t at = 0; at < name.size(); ++at) {
            GraphDesc saved = baseGraph(), now = baseGraph();
            saved.resources[1].name = name;
            now.resources[1].name = name;
            EXPECT_TRUE(reusable(saved, {}, now, {})) << name;
            now.resources[1].name[at] ^= 1;
            EXPECT_FALSE(reusable(saved, {}, now, {})) << name << ", byte " << at;
            now = baseGraph();
            now.passes[1].name = name;
            saved.passes[1].name = name;
            now.passes[1].name[at] ^= 0x20;
            EXPECT_FALSE(reusable(saved, {}, now, {})) << name << ", byte " << at;
        }
    }
}

// The bytes between fields, and a clear value's bytes while it is not engaged, are
// whatever their last writer left: equal declarations must match whatever those hold.
TEST(PlanSnapshot, PaddingAndDisengagedClearValuesDoNotDefeatReuse) {
    GraphDesc saved = baseGraph(), now = baseGraph();
    auto scribble = [](void* object, std::size_t from, std::size_t to, unsigned char value) {
        std::memset(static_cast<unsigned char*>(object) + from, value, to - from);
    };
    for (ResourceDecl& r : now.resources) {
        // The gaps of ResourceDecl on this ABI (plan_snapshot.cpp asserts its size).
        for (auto [from, to] : {std::pair<std::size_t, std::size_t>{68, 72},
                                {81, 88},
                                {92, 96},
                                {116, 120},
                                {137, 144},
                                {165, 168},
                                {172, 176}})
            scribble(&r, from, to, 0xA5);
    }
    for (PassDecl& p : now.passes)
        for (AccessDecl& a : p.accesses) {
            scribble(&a, 9, 12, 0x5A);
            if (!a.clear)
                scribble(&a, offsetof(AccessDecl, clear), offsetof(AccessDecl, clear) + sizeof(ClearValue),
                         0x77);
        }
    EXPECT_TRUE(reusable(saved, {}, now, {}));
    EXPECT_TRUE(reusable(now, {}, saved, {}));
}

// Saving a frame like the last one keeps every buffer: a snapshot of the same shape
// matches the new declarations exactly and forgets the old ones.
TEST(PlanSnapshot, SavingAgainReplacesTheLastFrame) {
    PlanSnapshot snapshot;
    GraphDesc big = baseGraph();
    big.passes.push_back(big.passes[1]);
    big.passes.back().name = "a pass with a name longer than sixteen bytes";
    snapshot.save(big, {});
    EXPECT_TRUE(snapshot.matches(big, {}));
    snapshot.save(baseGraph(), {});
    EXPECT_FALSE(snapshot.matches(big, {}));
    EXPECT_TRUE(snapshot.matches(baseGraph(), {}));
    EXPECT_EQ(snapshot.imports(), std::vector<ResourceId>{2});
}
