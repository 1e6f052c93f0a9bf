// Checks the executor makes before its first Vulkan call of a frame (issue 15), on
// lavapipe with validation: the errors name the resource, and nothing reaches Vulkan.
#include "gpu_test.h"
#include "graph/detail/declaration_checks.h"
#include "graph/executor.h"

#include <string>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

// Issue 15: a shape-only import (no image bound) cannot run: a clear error naming it,
// before any Vulkan object is made, instead of a null dereference while recording.
TEST_F(GpuTest, ShapeOnlyImportIsRejectedAtExecuteNamingTheResource) {
    auto& ctx = context();
    RenderGraph g({16, 16});
    ImportedState state = ImportedState::leftForTransferRead();
    state.hasContent = false;
    auto ghost = g.importTexture("ghost", VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, 1, state);
    g.addPass(
        "fill", PassKind::Transfer, [&](PassBuilder& p) { ghost = p.copyDestination(ghost); },
        [](PassContext&) {});
    GraphExecutor executor(ctx);
    try {
        executor.execute(g);
        FAIL() << "executing a shape-only import must throw";
    } catch (const GraphError& e) {
        EXPECT_NE(std::string(e.what()).find("resource 'ghost'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("shape only"), std::string::npos) << e.what();
    }
    // Unused, it still has a final layout to reach: the old crash path.
    RenderGraph unused({16, 16});
    unused.importTexture("idle", VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, 1, state);
    EXPECT_THROW(executor.execute(unused), GraphError);
}

// Issue 15: textures beyond the device's limits are rejected, naming them, before Vulkan
// sees them (lavapipe: maxImageDimension2D 16384).
TEST_F(GpuTest, TextureBeyondTheDeviceLimitIsRejectedBeforeVulkan) {
    auto& ctx = context();
    const uint32_t limit = ctx.properties().limits.maxImageDimension2D;
    ASSERT_LT(limit, kMaxDeclaredTextureDimension);
    RenderGraph g({16, 16});
    auto big = g.createTexture("big", {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(limit + 1, 4), 1, 1});
    g.addPass(
        "fill", PassKind::Compute,
        [&](PassBuilder& p) {
            big = p.writeStorage(big);
            p.sideEffect();
        },
        [](PassContext&) {});
    GraphExecutor executor(ctx);
    try {
        executor.execute(g);
        FAIL() << "a texture beyond maxImageDimension2D must throw";
    } catch (const GraphError& e) {
        EXPECT_NE(std::string(e.what()).find("resource 'big'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("maxImageDimension2D"), std::string::npos) << e.what();
    }
}
