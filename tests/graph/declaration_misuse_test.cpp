// Misuse of the declaration API (issue 15): every case is rejected where it is written,
// with a GraphError naming the pass and the resource, and leaves the graph usable.
#include "graph/detail/declaration_checks.h"
#include "graph_fixtures.h"

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::noop;
using glint::testing::rgba8;

namespace {

// The message of the GraphError that `declare` throws, or "(no error)".
template <class F> std::string errorOf(F&& declare) {
    try {
        declare();
    } catch (const GraphError& e) {
        return e.what();
    }
    return "(no error)";
}

#define EXPECT_MENTIONS(message, ...)                                                                        \
    do {                                                                                                     \
        const std::string m_ = (message);                                                                    \
        for (const char* part : {__VA_ARGS__})                                                               \
            EXPECT_NE(m_.find(part), std::string::npos) << "'" << part << "' missing from: " << m_;          \
    } while (0)

std::string samplingError(TextureHandle h, RenderGraph& g) {
    return errorOf([&] {
        g.addPass(
            "reader", PassKind::Compute, [&](PassBuilder& b) { b.sample(h); }, noop);
    });
}

TextureDesc withSize(TextureSize size) {
    TextureDesc d = rgba8();
    d.size = size;
    return d;
}

} // namespace

TEST(DeclarationMisuse, VersionNeverProducedIsRejectedNamingPassAndResource) {
    RenderGraph g({8, 8});
    const auto t = g.createTexture("albedo", rgba8());
    EXPECT_MENTIONS(samplingError({t.id, 0xFFFFFFFFu}, g), "pass 'reader'", "resource 'albedo'", "4294967295",
                    "never produced");
    EXPECT_MENTIONS(samplingError({t.id, 1}, g), "pass 'reader'", "resource 'albedo'", "version 1");
    EXPECT_TRUE(g.desc().passes.empty());
}

TEST(DeclarationMisuse, WriteOfTheMaximumVersionCannotWrap) {
    RenderGraph g({8, 8});
    const auto t = g.createTexture("t", rgba8());
    const std::string e = errorOf([&] {
        g.addPass(
            "writer", PassKind::Compute,
            [&](PassBuilder& b) {
                (void)b.writeStorage({t.id, 0xFFFFFFFFu});
            },
            noop);
    });
    EXPECT_MENTIONS(e, "pass 'writer'", "resource 't'");
}

// A hand-built GraphDesc skips RenderGraph's checks: the compiler rejects a version no
// chain of writes can reach before it sizes its version table by it (0xFFFFFFFF + 1 wraps).
TEST(DeclarationMisuse, HandBuiltDescWithAnUnreachableVersionIsRejectedByTheCompiler) {
    for (const Access access : {Access::StorageWrite, Access::SampledRead})
        for (const uint32_t version : {0xFFFFFFFFu, 0xFFFFFFFEu, 3u}) {
            GraphDesc desc;
            desc.outputExtent = {8, 8};
            ResourceDecl t;
            t.name = "hand-made";
            desc.resources.push_back(t);
            PassDecl p;
            p.name = "writer";
            p.accesses.push_back({0, 0, Access::StorageWrite, {}, {}});
            p.accesses.push_back({0, version, access, {}, {}});
            desc.passes.push_back(p);
            const std::string e =
                errorOf([&] { (void)compileGraph(desc, {}, glint::testing::fakeRequirements); });
            const std::string versionText = std::to_string(version); // outlives the mention loop
            EXPECT_MENTIONS(e, "pass 'writer'", "resource 'hand-made'", versionText.c_str(), "cannot exist");
        }
}

TEST(DeclarationMisuse, ForeignAndDefaultHandlesAreRejected) {
    RenderGraph other({8, 8});
    for (int i = 0; i < 5; ++i)
        other.createTexture("o" + std::to_string(i), rgba8());
    const auto foreign = other.createTexture("foreign", rgba8());
    RenderGraph g({8, 8});
    g.createTexture("mine", rgba8());
    EXPECT_MENTIONS(samplingError(foreign, g), "pass 'reader'", "did not create", "resource id 5");
    EXPECT_MENTIONS(samplingError(TextureHandle{}, g), "pass 'reader'", "did not create");
    EXPECT_MENTIONS(errorOf([&] { g.markOutput(foreign); }), "markOutput", "did not create");
}

TEST(DeclarationMisuse, TextureThroughBufferHandleAndBackIsRejected) {
    RenderGraph g({8, 8});
    const auto tex = g.createTexture("colour", rgba8());
    const auto buf = g.createBuffer("counts", {64});
    EXPECT_MENTIONS(errorOf([&] {
                        g.addPass(
                            "misread", PassKind::Compute,
                            [&](PassBuilder& b) {
                                b.read(BufferHandle{tex.id, 0}, Access::StorageRead);
                            },
                            noop);
                    }),
                    "pass 'misread'", "resource 'colour'", "texture used through a buffer handle");
    EXPECT_MENTIONS(samplingError(TextureHandle{buf.id, 0}, g), "pass 'reader'", "resource 'counts'",
                    "buffer used through a texture handle");
    EXPECT_MENTIONS(errorOf([&] {
                        g.markOutput(TextureHandle{buf.id, 0});
                    }),
                    "markOutput", "resource 'counts'");
}

TEST(DeclarationMisuse, ReadAndWriteMustMatchTheirAccess) {
    RenderGraph g({8, 8});
    const auto buf = g.createBuffer("counts", {64});
    EXPECT_MENTIONS(errorOf([&] {
                        g.addPass(
                            "p", PassKind::Compute,
                            [&](PassBuilder& b) { b.read(buf, Access::StorageWrite); }, noop);
                    }),
                    "pass 'p'", "write access");
    EXPECT_MENTIONS(errorOf([&] {
                        g.addPass(
                            "q", PassKind::Compute,
                            [&](PassBuilder& b) { (void)b.write(buf, Access::SampledRead); }, noop);
                    }),
                    "pass 'q'", "read access");
}

TEST(DeclarationMisuse, ThrowingSetupLeavesTheGraphUnchanged) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    g.addPass(
        "first", PassKind::Compute, [&](PassBuilder& b) { t = b.writeStorage(t); }, noop);
    const GraphDesc before = g.desc();
    TextureHandle fromFailedPass;
    EXPECT_THROW(g.addPass(
                     "throws", PassKind::Compute,
                     [&](PassBuilder& b) {
                         fromFailedPass = b.writeStorage(t); // would make version 2
                         g.createTexture("made-in-setup", rgba8());
                         g.addPass(
                             "nested", PassKind::Compute, [&](PassBuilder& n) { n.sample(t); }, noop);
                         throw std::runtime_error("user setup failed");
                     },
                     noop),
                 std::runtime_error);
    EXPECT_EQ(g.desc().passes.size(), before.passes.size());
    EXPECT_EQ(g.desc().resources.size(), before.resources.size());
    EXPECT_EQ(g.desc().outputs.size(), before.outputs.size());
    EXPECT_EQ(g.desc().passes[0].accesses.size(), 1u);
    EXPECT_EQ(g.latestVersion(t.id), 1u);
    // The version the failed pass would have made was never produced.
    EXPECT_MENTIONS(samplingError(fromFailedPass, g), "version 2", "never produced");
    // Passes and execute callbacks stay in step: the next pass gets the next slot in both.
    const PassId next = g.addPass(
        "second", PassKind::Compute, [&](PassBuilder& b) { b.sample(t); }, noop);
    EXPECT_EQ(next, 1u);
    EXPECT_TRUE(static_cast<bool>(g.executeFn(next)));
    EXPECT_EQ(g.desc().passes[next].name, "second");
    g.markOutput(t);
    EXPECT_NO_THROW(compile(g));
}

TEST(DeclarationMisuse, BadRelativeSizesAreRejectedNamingTheResource) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (float scale : {-1.0f, 0.0f, nan, inf, -inf, 1e9f}) {
        RenderGraph g({64, 64});
        EXPECT_MENTIONS(
            errorOf([&] { g.createTexture("scaled", withSize(TextureSize::relative(scale, 1.0f))); }),
            "resource 'scaled'", "relative size");
        EXPECT_MENTIONS(
            errorOf([&] { g.createTexture("scaledY", withSize(TextureSize::relative(1.0f, scale))); }),
            "resource 'scaledY'", "y scale");
        EXPECT_MENTIONS(errorOf([&] {
                            g.createHistoryTexture("history", withSize(TextureSize::relative(scale, scale)));
                        }),
                        "resource 'history'");
        EXPECT_TRUE(g.desc().resources.empty());
    }
}

TEST(DeclarationMisuse, BadAbsoluteSizesLayersAndMipsAreRejected) {
    RenderGraph g({64, 64});
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("empty", withSize(TextureSize::absolute(0, 16))); }),
                    "resource 'empty'", "0x16");
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("huge", withSize(TextureSize::absolute(100000, 4))); }),
                    "resource 'huge'", "100000x4");
    TextureDesc layers0 = rgba8();
    layers0.layers = 0;
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("noLayers", layers0); }), "resource 'noLayers'",
                    "0 array layers");
    TextureDesc mips0 = rgba8();
    mips0.mipLevels = 0;
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("noMips", mips0); }), "resource 'noMips'", "0 mip levels");
    TextureDesc tooMany = rgba8(); // 64x64 has 7 levels
    tooMany.mipLevels = 8;
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("tooManyMips", tooMany); }), "resource 'tooManyMips'",
                    "only 7");
    TextureDesc badFormat = rgba8();
    badFormat.format = static_cast<VkFormat>(123456);
    EXPECT_MENTIONS(errorOf([&] { g.createTexture("oddFormat", badFormat); }), "resource 'oddFormat'");
    EXPECT_MENTIONS(errorOf([&] { g.createBuffer("noBytes", {0}); }), "resource 'noBytes'", "size 0");
    EXPECT_MENTIONS(errorOf([&] { g.createBuffer("allBytes", {~VkDeviceSize(0)}); }), "resource 'allBytes'");
    EXPECT_MENTIONS(errorOf([&] {
                        g.importTexture("shape", VK_FORMAT_R8G8B8A8_UNORM, {0, 0}, 1, ImportedState{});
                    }),
                    "resource 'shape'");
    EXPECT_MENTIONS(errorOf([&] {
                        g.importTexture("shapeMips", VK_FORMAT_R8G8B8A8_UNORM, {4, 4}, 0, ImportedState{});
                    }),
                    "resource 'shapeMips'", "0 mip levels");
    EXPECT_TRUE(g.desc().resources.empty());
    TextureDesc full = rgba8();
    full.mipLevels = kAllMips;
    EXPECT_NO_THROW(g.createTexture("fullChain", full));
}

TEST(DeclarationMisuse, MipRangesThatWrapOrOverrunAreRejected) {
    RenderGraph g({64, 64});
    TextureDesc d = rgba8();
    d.mipLevels = 4;
    auto t = g.createTexture("pyramid", d);
    g.addPass(
        "fill", PassKind::Compute, [&](PassBuilder& b) { t = b.writeStorage(t); }, noop);
    auto rangeError = [&](SubresourceRange r) {
        return errorOf([&] {
            g.addPass(
                "reduce", PassKind::Compute, [&](PassBuilder& b) { b.sample(t, r); }, noop);
        });
    };
    // 2 + 0xFFFFFFFE wraps to 0 in 32 bits.
    EXPECT_MENTIONS(rangeError({2, 0xFFFFFFFEu}), "pass 'reduce'", "resource 'pyramid'", "exceeds");
    EXPECT_MENTIONS(rangeError({1, 0}), "pass 'reduce'", "resource 'pyramid'", "mipCount 0");
    EXPECT_MENTIONS(rangeError({4, 1}), "pass 'reduce'", "resource 'pyramid'", "starts at 4");
    EXPECT_MENTIONS(rangeError({kAllMips, kAllMips}), "pass 'reduce'", "resource 'pyramid'");
    EXPECT_MENTIONS(errorOf([&] {
                        g.addPass(
                            "draw", PassKind::Graphics,
                            [&](PassBuilder& b) { (void)b.colorAttachment(t, {}, 0xFFFFFFFFu); }, noop);
                    }),
                    "pass 'draw'", "resource 'pyramid'");
    EXPECT_EQ(g.desc().passes.size(), 1u);
    EXPECT_EQ(rangeError({1, 3}), "(no error)");
}

TEST(DeclarationMisuse, MemoryPlanSumsCannotWrap) {
    RenderGraph g({8, 8});
    auto a = g.createTexture("a", rgba8());
    auto b = g.createTexture("b", rgba8());
    g.addPass(
        "both", PassKind::Compute,
        [&](PassBuilder& p) {
            a = p.writeStorage(a);
            b = p.writeStorage(b);
            p.sideEffect();
        },
        noop);
    auto absurd = [](ResourceId, const ResourceDecl&, const ResourcePlan&) {
        return MemoryRequirements{~VkDeviceSize(0) - 8, 4096, 1};
    };
    EXPECT_MENTIONS(errorOf([&] { compileGraph(g.desc(), {}, absurd); }), "resource 'a'");
    // Each fits, two side by side do not: the block end would wrap.
    auto half = [](ResourceId, const ResourceDecl&, const ResourcePlan&) {
        return MemoryRequirements{VkDeviceSize(1) << 56, VkDeviceSize(1) << 56, 1};
    };
    std::vector<TextureHandle> many;
    for (int i = 0; i < 300; ++i)
        many.push_back(g.createTexture("t" + std::to_string(i), rgba8()));
    g.addPass(
        "all", PassKind::Compute,
        [&](PassBuilder& p) {
            for (TextureHandle& t : many)
                t = p.writeStorage(t); // all alive at once: 300 * 2^56 bytes do not fit 64 bits
            p.sideEffect();
        },
        noop);
    EXPECT_MENTIONS(errorOf([&] { compileGraph(g.desc(), {}, half); }), "overflows");
}

TEST(DeclarationMisuse, CheckedArithmeticHelpers) {
    EXPECT_EQ(checkedAdd(1, 2, "x"), 3u);
    EXPECT_EQ(checkedAlignUp(5, 4, "x"), 8u);
    EXPECT_EQ(checkedAlignUp(5, 0, "x"), 5u);
    EXPECT_MENTIONS(errorOf([] { checkedAdd(~VkDeviceSize(0), 1, "thing"); }), "thing", "overflows");
    EXPECT_MENTIONS(errorOf([] { checkedAlignUp(~VkDeviceSize(0) - 1, 4096, "other"); }), "other");
}

TEST(DeclarationMisuse, SetupMayMarkItsOwnWriteAsOutputAndLosesItOnThrow) {
    RenderGraph g({8, 8});
    auto t = g.createTexture("t", rgba8());
    EXPECT_THROW(g.addPass(
                     "throws", PassKind::Compute,
                     [&](PassBuilder& b) {
                         g.markOutput(b.writeStorage(t));
                         throw std::runtime_error("after markOutput");
                     },
                     noop),
                 std::runtime_error);
    EXPECT_TRUE(g.desc().outputs.empty());
    g.addPass(
        "writes", PassKind::Compute, [&](PassBuilder& b) { g.markOutput(b.writeStorage(t)); }, noop);
    EXPECT_EQ(g.desc().outputs.size(), 1u);
    EXPECT_MENTIONS(errorOf([&] { g.markOutput(TextureHandle{t.id, 2}); }), "markOutput", "version 2");
}
