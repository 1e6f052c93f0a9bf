// validate() keeps what it derived from the last compile's declarations (a key per plain
// transient texture, the last unique pass names, the slot layout) and leaves it in place
// when the declarations repeat. One compiler fed declarations that change in place, one
// field at a time, must give exactly what a fresh compile gives: the same plan or the same
// error, whatever the last frame was.
#include "graph/graph_export.h"
#include "graph_fixtures.h"

#include <functional>
#include <string>
#include <vector>

namespace glint::testing {
namespace {

using namespace graph;

GraphDesc baseFrame() {
    RenderGraph g({320, 180});
    ImportedState present;
    present.hasContent = false;
    present.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    auto output = g.importTexture("output", VK_FORMAT_R8G8B8A8_UNORM, {320, 180}, 1, present);
    auto a = g.createTexture("a", rgba8());
    auto b = g.createTexture("b", {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(0.5f, 0.5f)});
    auto c = g.createTexture("c", {VK_FORMAT_R32_SFLOAT, TextureSize::relative(0.25f, 0.25f)});
    auto stats = g.createBuffer("stats", {256});
    g.addPass(
        "first-pass", PassKind::Compute, [&](PassBuilder& p) { a = p.writeStorage(a); }, noop);
    g.addPass(
        "first-pasx", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a);
            b = p.writeStorage(b);
            stats = p.write(stats, Access::StorageWrite);
        },
        noop);
    g.addPass(
        "third-pass-with-a-long-name", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(b);
            p.read(stats, Access::StorageRead);
            c = p.writeStorage(c);
        },
        noop);
    g.addPass(
        "last", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(c);
            p.sample(a);
            output = p.writeStorage(output);
        },
        noop);
    g.markOutput(output);
    return g.desc();
}

// The plan text, or the error; `plan` holds the whole plan (extents, mips, memory), which
// the text leaves out.
std::string outcome(const GraphDesc& desc, GraphCompiler* compiler, CompiledGraph& plan) {
    try {
        if (compiler)
            compiler->compile(desc, {}, fakeRequirements, plan);
        else
            plan = compileGraph(desc, {}, fakeRequirements);
        return planText(desc, plan);
    } catch (const GraphError& e) {
        return std::string("error: ") + e.what();
    }
}

TEST(ValidateReuse, DeclarationsChangedInPlaceCompileAsFresh) {
    const GraphDesc base = baseFrame();
    ResourceId a = kInvalidId, b = kInvalidId, stats = kInvalidId;
    for (ResourceId r = 0; r < base.resources.size(); ++r) {
        a = base.resources[r].name == "a" ? r : a;
        b = base.resources[r].name == "b" ? r : b;
        stats = base.resources[r].name == "stats" ? r : stats;
    }
    ASSERT_NE(a, kInvalidId);
    ASSERT_NE(b, kInvalidId);
    ASSERT_NE(stats, kInvalidId);
    // Each change applies to the base frame; between two changes the base frame compiles
    // again, so every change is tested against a compiler that has seen the base.
    const std::vector<std::function<void(GraphDesc&)>> changes = {
        [](GraphDesc&) {},
        [&](GraphDesc& d) { d.resources[b].texture.format = VK_FORMAT_R8G8B8A8_UNORM; },
        [&](GraphDesc& d) { d.resources[b].texture.format = VK_FORMAT_D32_SFLOAT; }, // no storage
        [&](GraphDesc& d) { d.resources[b].texture.format = static_cast<VkFormat>(123456); },
        [&](GraphDesc& d) { d.resources[b].texture.size.scaleX = 0.75f; },
        [&](GraphDesc& d) { d.resources[b].texture.mipLevels = kAllMips; }, // new mips: new layout
        [&](GraphDesc& d) { d.resources[a].texture.mipLevels = 3; },
        [&](GraphDesc& d) { d.resources[b].texture.size = TextureSize::absolute(0, 4); }, // extent 0
        [&](GraphDesc& d) { d.resources[b].texture.size = TextureSize::absolute(17, 9); },
        [&](GraphDesc& d) {
            d.outputExtent = {640, 360};
        },
        [&](GraphDesc& d) {
            d.outputExtent = {1, 1};
        },
        [&](GraphDesc& d) {
            d.resources[b].imported = true;
            d.resources[b].importedExtent = {8, 8};
            d.resources[b].importedMips = 2;
        },
        [&](GraphDesc& d) {
            d.resources[a].imported = true;
            d.resources[a].importedExtent = {320, 180};
            d.resources[a].importedImageUsage = VK_IMAGE_USAGE_SAMPLED_BIT; // no storage usage
        },
        [&](GraphDesc& d) { d.resources[a].hasHistory = true; },
        [&](GraphDesc& d) { d.resources[b].historyOf = a; },
        [&](GraphDesc& d) { d.resources[b].kind = ResourceKind::Buffer; },
        [&](GraphDesc& d) { d.resources[stats].buffer.size = 0; },
        [&](GraphDesc& d) { d.resources.pop_back(); },
        [&](GraphDesc& d) { d.outputs.push_back({b}); },
        [&](GraphDesc& d) { d.outputs.clear(); },
        // Names: a duplicate, and same-length names that differ in one byte at either end,
        // at lengths around the 4- and 8-byte words the compare loads.
        [](GraphDesc& d) { d.passes[1].name = d.passes[0].name; },
        [](GraphDesc& d) { d.passes[3].name = d.passes[1].name; },
        [](GraphDesc& d) { d.passes[2].name = d.passes[0].name; },
        [](GraphDesc& d) { d.passes[1].name = "first-pass"; }, // same length, one byte: a duplicate
        [](GraphDesc& d) { d.passes[0].name = "first-pasx"; },
        [](GraphDesc& d) { d.passes[1].name = "p3"; },
        [](GraphDesc& d) { d.passes[0].name = "first-pasS"; },
        [](GraphDesc& d) { d.passes[0].name = "First-pass"; },
        [](GraphDesc& d) { d.passes[2].name = "third-pass-with-a-long-namE"; },
        [](GraphDesc& d) { d.passes[2].name = "third-pass-with-b-long-name"; },
        [](GraphDesc& d) { d.passes[3].name = "lasT"; },
        [](GraphDesc& d) { d.passes[3].name = ""; },
        [](GraphDesc& d) { d.passes.pop_back(); },
        // A duplicate name is reported before any error of the accesses, outputs or imports,
        // although the access walk (which compares the names) runs before those checks.
        [](GraphDesc& d) {
            d.passes[2].name = d.passes[0].name;
            d.passes[1].accesses[0].resource = 99;
        },
        [](GraphDesc& d) {
            d.passes[3].name = d.passes[1].name;
            d.outputs.push_back({99});
        },
        [&](GraphDesc& d) {
            d.passes[1].name = d.passes[0].name;
            d.resources[a].imported = true;
            d.resources[a].importedExtent = {320, 180};
            d.resources[a].importedState.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        },
        // More records than the last compile's (they grow during the walk), and fewer with a
        // version past the new count (the walk tested versions against the last count).
        [&](GraphDesc& d) {
            for (int i = 0; i < 40; ++i)
                d.passes[3].accesses.push_back({stats, 1, Access::StorageRead});
        },
        [](GraphDesc& d) {
            d.passes.pop_back();
            d.passes[2].accesses.pop_back();
            d.passes[1].accesses[0].version = 7;
        },
        [](GraphDesc& d) { d.passes[1].accesses[0].version = 7; }, // no chain of writes reaches it
        [](GraphDesc& d) { d.passes[1].accesses[0].resource = 99; },
        [](GraphDesc& d) { d.passes[1].accesses[0].range = SubresourceRange::mip(1); },
    };
    GraphCompiler compiler;
    CompiledGraph reused, fresh;
    uint32_t errors = 0;
    for (std::size_t i = 0; i < changes.size(); ++i)
        for (int twice = 0; twice < 2; ++twice) { // the second time, the last frame was this one
            GraphDesc d = base;
            changes[i](d);
            const std::string expected = outcome(d, nullptr, fresh);
            ASSERT_EQ(outcome(d, &compiler, reused), expected) << "change " << i << ", time " << twice;
            const bool failed = expected.rfind("error: ", 0) == 0;
            ASSERT_TRUE(failed || reused == fresh) << "change " << i << ", time " << twice;
            errors += failed;
            ASSERT_EQ(outcome(base, &compiler, reused), outcome(base, nullptr, fresh))
                << "after change " << i;
            ASSERT_TRUE(reused == fresh) << "after change " << i;
        }
    EXPECT_GT(errors, 20u); // the changes above are mostly errors; a test that cannot fail is none
}

} // namespace
} // namespace glint::testing
