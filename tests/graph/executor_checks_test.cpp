// The executor's pre-Vulkan checks with made-up device limits (issue 15): no device needed.
#include "graph/detail/executor_checks.h"
#include "graph_fixtures.h"

using namespace glint::graph;
using glint::testing::compile;
using glint::testing::noop;

namespace {

DeviceLimits smallDevice() {
    DeviceLimits l;
    l.maxImageDimension2D = 4096;
    l.maxImageArrayLayers = 256;
    l.maxMemoryAllocationSize = VkDeviceSize(64) << 20;
    l.deviceLocalBytes = VkDeviceSize(128) << 20;
    return l;
}

std::string runnableError(const RenderGraph& g, const DeviceLimits& limits = smallDevice()) {
    try {
        checkRunnable(g, limits);
    } catch (const GraphError& e) {
        return e.what();
    }
    return "(no error)";
}

RenderGraph oneTexture(const TextureDesc& desc, Extent output = {64, 64}) {
    RenderGraph g(output);
    auto t = g.createTexture("subject", desc);
    g.addPass(
        "fill", PassKind::Compute,
        [&](PassBuilder& b) {
            t = b.writeStorage(t);
            b.sideEffect();
        },
        noop);
    return g;
}

} // namespace

TEST(ExecutorChecks, ShapeOnlyImportsCannotRun) {
    RenderGraph g({16, 16});
    g.importTexture("ghost", VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, 1, ImportedState{});
    const std::string e = runnableError(g);
    EXPECT_NE(e.find("resource 'ghost'"), std::string::npos) << e;
    EXPECT_NE(e.find("shape only"), std::string::npos) << e;
}

TEST(ExecutorChecks, ExtentLayersAndBytesAgainstTheDevice) {
    const TextureDesc fits{VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(4096, 4), 1, 1};
    EXPECT_EQ(runnableError(oneTexture(fits)), "(no error)");
    const TextureDesc wide{VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(4097, 4), 1, 1};
    std::string e = runnableError(oneTexture(wide));
    EXPECT_NE(e.find("resource 'subject'"), std::string::npos) << e;
    EXPECT_NE(e.find("maxImageDimension2D = 4096"), std::string::npos) << e;
    // Relative sizes are checked at the size they take (4 x 1200 = 4800 > 4096).
    const TextureDesc scaled{VK_FORMAT_R8G8B8A8_UNORM, TextureSize::relative(4.0f, 1.0f), 1, 1};
    e = runnableError(oneTexture(scaled, {1200, 16}));
    EXPECT_NE(e.find("4800x16"), std::string::npos) << e;
    const TextureDesc layered{VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(4, 4), 1, 257};
    e = runnableError(oneTexture(layered));
    EXPECT_NE(e.find("maxImageArrayLayers"), std::string::npos) << e;
    // 4096 x 4096 x 16 bytes = 256 MiB, beyond one 64 MiB allocation.
    const TextureDesc heavy{VK_FORMAT_R32G32B32A32_SFLOAT, TextureSize::absolute(4096, 4096), 1, 1};
    e = runnableError(oneTexture(heavy));
    EXPECT_NE(e.find("resource 'subject'"), std::string::npos) << e;
    EXPECT_NE(e.find("largest allocation"), std::string::npos) << e;
}

TEST(ExecutorChecks, HistoryTexturesAreCheckedToo) {
    RenderGraph g({64, 64});
    auto h = g.createHistoryTexture("accumulated",
                                    {VK_FORMAT_R8G8B8A8_UNORM, TextureSize::absolute(8192, 8), 1, 1});
    g.addPass(
        "accumulate", PassKind::Compute, [&](PassBuilder& b) { (void)b.writeStorage(h.current); }, noop);
    const std::string e = runnableError(g);
    EXPECT_NE(e.find("resource 'accumulated"), std::string::npos) << e;
}

TEST(ExecutorChecks, MemoryPlanAgainstAllocationAndHeap) {
    RenderGraph g({1024, 1024});
    const TextureDesc big{VK_FORMAT_R32G32B32A32_SFLOAT, TextureSize::relative(), 1, 1}; // 16 MiB
    auto a = g.createTexture("a", big);
    auto b = g.createTexture("b", big);
    g.addPass(
        "both", PassKind::Compute,
        [&](PassBuilder& p) {
            a = p.writeStorage(a);
            b = p.writeStorage(b);
            p.sideEffect();
        },
        noop);
    const CompiledGraph plan = compile(g);
    DeviceLimits limits = smallDevice();
    EXPECT_NO_THROW(checkMemoryPlan(g.desc(), plan, limits));
    limits.maxMemoryAllocationSize = VkDeviceSize(20) << 20;
    try {
        checkMemoryPlan(g.desc(), plan, limits);
        FAIL() << "a 32 MiB block cannot be one 20 MiB allocation";
    } catch (const GraphError& e) {
        EXPECT_NE(std::string(e.what()).find("'a', 'b'"), std::string::npos) << e.what();
    }
    limits = smallDevice();
    limits.deviceLocalBytes = VkDeviceSize(16) << 20;
    EXPECT_THROW(checkMemoryPlan(g.desc(), plan, limits), GraphError);
}
