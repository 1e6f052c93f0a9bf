// RenderGraph::reset() keeps last frame's declarations where they are and the next frame
// reuses them by index (issue 13). These tests compare every field a reused graph declares
// with a fresh graph's, where the in-place reuse has its own paths: a pass whose setup adds
// a nested pass, desc() taken in the middle of a frame, frames of changing shape, and the
// texture checks skipped for a description the same place had last frame.
#include "graph/graph_export.h"
#include "graph_fixtures.h"

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace glint::testing {
namespace {

using namespace graph;

// Every field of every declaration, as text: equal texts mean equal declarations.
std::string everything(const GraphDesc& d) {
    std::ostringstream o;
    o << "extent " << d.outputExtent.width << "x" << d.outputExtent.height << "\n";
    for (const ResourceDecl& r : d.resources) {
        const TextureDesc& t = r.texture;
        o << "resource '" << r.name << "' kind " << int(r.kind) << " format " << t.format << " mode "
          << int(t.size.mode) << " " << t.size.width << "x" << t.size.height << " scale " << t.size.scaleX
          << "," << t.size.scaleY << " mips " << t.mipLevels << " layers " << t.layers << " buffer "
          << r.buffer.size << " imported " << r.imported << " state " << r.importedState.initialLayout << ","
          << r.importedState.initialStage << "," << r.importedState.initialAccess << ","
          << r.importedState.finalLayout << "," << r.importedState.finalStage << ","
          << r.importedState.finalAccess << "," << r.importedState.hasContent << " extent "
          << r.importedExtent.width << "x" << r.importedExtent.height << " mips " << r.importedMips
          << " usage " << r.importedImageUsage << " historyOf " << r.historyOf << " hasHistory "
          << r.hasHistory << " historyLayout " << r.historyLayout << "\n";
    }
    for (const PassDecl& p : d.passes) {
        o << "pass '" << p.name << "' kind " << int(p.kind) << " sideEffect " << p.sideEffect << "\n";
        for (const AccessDecl& a : p.accesses) {
            o << "  " << a.resource << "@" << a.version << " " << accessName(a.access) << " mips "
              << a.range.baseMip << "+" << a.range.mipCount;
            if (a.clear)
                o << " clear " << a.clear->color[0] << "," << a.clear->color[1] << "," << a.clear->color[2]
                  << "," << a.clear->color[3] << "," << a.clear->depth;
            o << "\n";
        }
    }
    for (const OutputDecl& out : d.outputs)
        o << "output " << out.resource << "\n";
    return o.str();
}

// A frame of `shape` 0..3: different resource kinds at the same indices, passes whose
// setup declares a nested pass between its own accesses, and a desc() taken mid-frame.
void declareShape(RenderGraph& g, int shape) {
    ImportedState present;
    present.hasContent = false;
    present.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    auto output = g.importTexture("output", VK_FORMAT_R8G8B8A8_UNORM, {64, 36}, 1, present);
    BufferHandle stats;
    if (shape % 2 == 0)
        stats = g.createBuffer("statistics-buffer-with-a-long-name", {256});
    auto a = g.createTexture("a", {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(0.5f, 0.5f)});
    auto b = g.createTexture(shape == 1 ? "b-renamed-to-something-longer" : "b",
                             {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(16, 8), kAllMips});
    g.addPass(
        "fill", PassKind::Graphics,
        [&](PassBuilder& p) {
            a = p.colorAttachment(a, ClearValue::rgba(1, 2, 3, 4));
            if (shape >= 2) {
                // A nested pass, committed before this one, in the middle of its accesses.
                g.addPass(
                    "nested-" + std::to_string(shape), PassKind::Compute,
                    [&](PassBuilder& n) {
                        b = n.writeStorage(b);
                        if (shape == 3)
                            (void)g.desc(); // sets aside the spares while two setups run
                    },
                    noop);
            }
            b = shape >= 2 ? p.readWriteStorage(b) : p.writeStorage(b);
            if (stats.valid())
                stats = p.write(stats, Access::StorageWrite);
        },
        noop);
    if (shape == 1)
        (void)g.desc(); // mid-frame, outside any setup
    for (int i = 0; i < shape; ++i)
        g.addPass(
            "extra" + std::to_string(i), PassKind::Compute,
            [&](PassBuilder& p) { a = p.readWriteStorage(a); }, noop);
    g.addPass(
        "resolve", PassKind::Compute,
        [&](PassBuilder& p) {
            p.sample(a);
            if (shape == 0)
                (void)g.desc(); // inside a setup whose accesses go straight into their declaration
            p.sample(b, {1, 2});
            output = p.writeStorage(output);
            p.sideEffect();
        },
        noop);
    g.markOutput(output);
}

TEST(DeclarationInPlace, EveryFieldOfAReusedFrameIsAFreshFramesOne) {
    RenderGraph reused({64, 36});
    for (int shape : {3, 0, 2, 1, 1, 3, 2, 0, 3}) {
        reused.reset({64, 36});
        declareShape(reused, shape);
        RenderGraph fresh({64, 36});
        declareShape(fresh, shape);
        ASSERT_EQ(everything(reused.desc()), everything(fresh.desc())) << "shape " << shape;
        EXPECT_EQ(planText(reused.desc(), compile(reused)), planText(fresh.desc(), compile(fresh)));
    }
}

TEST(DeclarationInPlace, AFailedSetupWithANestedPassLeavesTheFrameAsAFreshOne) {
    RenderGraph reused({64, 36});
    declareShape(reused, 3); // larger: every declaration below reuses one of these
    reused.reset({64, 36});
    auto t = reused.createTexture("t", rgba8());
    EXPECT_THROW(reused.addPass(
                     "throws", PassKind::Compute,
                     [&](PassBuilder& b) {
                         b.sample(t);
                         reused.addPass(
                             "nested", PassKind::Compute, [&](PassBuilder& n) { (void)n.writeStorage(t); },
                             noop);
                         (void)reused.createTexture("dropped", rgba8());
                         throw std::runtime_error("user setup failed");
                     },
                     noop),
                 std::runtime_error);
    reused.addPass(
        "kept", PassKind::Compute, [&](PassBuilder& b) { t = b.writeStorage(t); }, noop);

    RenderGraph fresh({64, 36});
    auto f = fresh.createTexture("t", rgba8());
    fresh.addPass(
        "kept", PassKind::Compute, [&](PassBuilder& b) { f = b.writeStorage(f); }, noop);
    EXPECT_EQ(everything(reused.desc()), everything(fresh.desc()));
    EXPECT_EQ(t.version, f.version);
}

std::string declarationError(const std::function<void()>& declare) {
    try {
        declare();
    } catch (const GraphError& e) {
        return e.what();
    }
    return "(no error)";
}

// A relative texture 40 times the output is fine at 1000 texels wide and too big at 1920:
// the skipped checks of a reused declaration must not carry over to another extent.
TEST(DeclarationInPlace, TextureChecksAreRedoneForAnotherOutputExtent) {
    const TextureDesc wide{VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(40.0f, 1.0f)};
    RenderGraph reused({1000, 100});
    for (int frame = 0; frame < 3; ++frame) {
        reused.reset({1000, 100});
        EXPECT_EQ(declarationError([&] { reused.createTexture("wide", wide); }), "(no error)");
    }
    reused.reset({1920, 100});
    RenderGraph fresh({1920, 100});
    const std::string expected = declarationError([&] { fresh.createTexture("wide", wide); });
    EXPECT_NE(expected, "(no error)");
    EXPECT_EQ(declarationError([&] { reused.createTexture("wide", wide); }), expected);
    reused.reset({1000, 100});
    EXPECT_EQ(declarationError([&] { reused.createTexture("wide", wide); }), "(no error)");
}

// Descriptions the quick test does not pass (explicit mip counts, odd scales, unknown
// formats) get the full checks and their messages, on a fresh or a reused graph alike.
TEST(DeclarationInPlace, TextureErrorsOfAReusedGraphAreAFreshGraphsOnes) {
    const TextureDesc cases[] = {
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(0.5f, 0.5f), 12},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(0.5f, 0.5f), 5},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(16, 16), 6},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(16, 16), 5},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(-1.0f, 1.0f)},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(1.0f, 0.0f)},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(0, 4)},
        {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(1.0f, 1.0f), 1, 0},
        {VK_FORMAT_A8B8G8R8_SNORM_PACK32, TextureSize::relative(1.0f, 1.0f)},
        {VK_FORMAT_R16G16B16A16_SFLOAT, TextureSize::relative(0.25f, 0.75f), kAllMips, 3},
    };
    RenderGraph reused({1920, 1080});
    for (int frame = 0; frame < 3; ++frame) {
        reused.reset({1920, 1080});
        for (const TextureDesc& desc : cases) {
            RenderGraph fresh({1920, 1080});
            EXPECT_EQ(declarationError([&] { reused.createTexture("t", desc); }),
                      declarationError([&] { fresh.createTexture("t", desc); }));
        }
    }
}

// The declaration checks leave a relative texture of 0 mips to the compiler while the
// output extent is empty; its accesses then fail the mip range check, as they always did.
TEST(DeclarationInPlace, ATextureWithoutMipsFailsItsMipRangeCheck) {
    for (int frame = 0; frame < 2; ++frame) {
        RenderGraph g({0, 0});
        const auto t = g.createTexture("no-mips", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(), 0});
        const auto h =
            g.createHistoryTexture("no-mips-history", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(), 0});
        for (const TextureHandle handle : {t, h.current, h.previous})
            EXPECT_NE(declarationError([&] {
                          g.addPass(
                              "reads", PassKind::Compute, [&](PassBuilder& b) { b.sample(handle); }, noop);
                      }).find("mip range starts at 0 but it has 0 mip level(s)"),
                      std::string::npos);
    }
}

// A pass declared in place raises a version as it declares the write (its commit does not
// walk its accesses again), but until it is committed latestVersion() answers the committed
// version, a nested pass cannot use the new one, and a failed setup takes it back: what a
// graph that raised versions only at commit did. Frame 0 appends its passes, frame 1 reuses them.
TEST(DeclarationInPlace, AWriteCountsOnlyForItsOwnPassUntilItIsCommitted) {
    RenderGraph g({64, 36});
    for (int frame = 0; frame < 2; ++frame) {
        g.reset({64, 36});
        auto t = g.createTexture("t", rgba8());
        auto buffer = g.createBuffer("b", {256});
        std::string nestedError;
        g.addPass(
            "outer", PassKind::Compute,
            [&](PassBuilder& b) {
                const TextureHandle written = b.writeStorage(t);
                EXPECT_EQ(written.version, 1u);
                EXPECT_EQ(g.latestVersion(t.id), 0u);
                b.sample(written); // its own new version
                buffer = b.write(buffer, Access::StorageWrite);
                EXPECT_EQ(g.latestVersion(buffer.id), 0u);
                nestedError = declarationError([&] {
                    g.addPass(
                        "nested", PassKind::Compute, [&](PassBuilder& n) { n.sample(written); }, noop);
                });
                EXPECT_EQ(g.latestVersion(t.id), 0u);
                t = b.readWriteStorage(written);
            },
            noop);
        EXPECT_NE(nestedError.find("pass 'nested'"), std::string::npos) << nestedError;
        EXPECT_NE(nestedError.find("handle version 1 was never produced (latest is 0)"), std::string::npos)
            << nestedError;
        EXPECT_EQ(t.version, 2u);
        EXPECT_EQ(g.latestVersion(t.id), 2u);
        EXPECT_EQ(g.latestVersion(buffer.id), 1u);

        EXPECT_THROW(g.addPass(
                         "fails", PassKind::Compute,
                         [&](PassBuilder& b) {
                             (void)b.writeStorage(t);
                             (void)b.write(buffer, Access::StorageWrite);
                             EXPECT_EQ(g.latestVersion(t.id), 2u);
                             throw std::runtime_error("user setup failed");
                         },
                         noop),
                     std::runtime_error);
        EXPECT_EQ(g.latestVersion(t.id), 2u);
        EXPECT_EQ(g.latestVersion(buffer.id), 1u);

        // desc() in the middle of a setup ends its declaring in place; its writes still count.
        g.addPass(
            "next", PassKind::Compute,
            [&](PassBuilder& b) {
                t = b.writeStorage(t);
                (void)g.desc();
                EXPECT_EQ(g.latestVersion(t.id), 2u);
                t = b.readWriteStorage(t);
            },
            noop);
        EXPECT_EQ(t.version, 4u);
        EXPECT_EQ(g.latestVersion(t.id), 4u);
        ASSERT_EQ(g.desc().passes.size(), 2u);
        EXPECT_EQ(g.desc().passes[1].accesses.size(), 2u);
    }
}

} // namespace
} // namespace glint::testing
