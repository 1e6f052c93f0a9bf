// Binding by the shader's names (graph/pass_bindings.h), on lavapipe with validation: a
// correct binding renders what the shader says, and each kind of mismatch between the
// pass and the shader (missing, extra, wrong type, wrong push-constant size, undeclared
// resource) is an error naming the pass, the shader and the binding.
#include "core/error.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu_test.h"
#include "graph/executor.h"
#include "graph/pass_context.h"
#include "test_passes.h"

#include <functional>
#include <string>

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

constexpr uint32_t kSize = 16;

struct PatternParams {
    uint32_t width, height, seed;
};

// One compute pass running test_pattern.comp (outImage, Params) into `out`, bound by `bind`.
void runPattern(gpu::Context& ctx, gpu::Image& out,
                const std::function<void(PassContext&, const gpu::ComputePipeline&, TextureHandle)>& bind) {
    const gpu::ComputePipeline pattern(ctx, glint::testing::testShader("test_pattern.comp"), {},
                                       "test_pattern.comp");
    RenderGraph g({kSize, kSize});
    auto target = g.importTexture("target", out, ImportedState::leftForTransferRead());
    g.addPass(
        "pattern", PassKind::Compute, [&](PassBuilder& b) { target = b.writeStorage(target); },
        [&, target](PassContext& pc) {
            bind(pc, pattern, target);
            vkCmdDispatch(pc.cmd(), kSize / 8, kSize / 8, 1);
        });
    GraphExecutor executor(ctx);
    executor.execute(g);
}

gpu::Image makeTarget(gpu::Context& ctx) {
    return gpu::Image(
        ctx, {"target", VK_FORMAT_R8G8B8A8_UNORM, kSize, kSize, 1, 1,
              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
}

// Runs `bind` and returns the error's text (empty when nothing was thrown).
std::string
errorOf(gpu::Context& ctx,
        const std::function<void(PassContext&, const gpu::ComputePipeline&, TextureHandle)>& bind) {
    gpu::Image out = makeTarget(ctx);
    try {
        runPattern(ctx, out, bind);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

void expectNames(const std::string& message, std::initializer_list<const char*> parts) {
    EXPECT_FALSE(message.empty()) << "no error was thrown";
    for (const char* part : parts)
        EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing from: " << message;
}

const PatternParams kParams{kSize, kSize, 5};

} // namespace

TEST_F(GpuTest, BindingByNameWritesWhatTheShaderSays) {
    auto& ctx = context();
    gpu::Image out = makeTarget(ctx);
    runPattern(ctx, out, [](PassContext& pc, const gpu::ComputePipeline& p, TextureHandle target) {
        pc.bindPipeline(p).bind("outImage", target).pushConstants(kParams).commit();
    });
    const auto pixels = gpu::readImage(ctx, out, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    std::size_t wrong = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const uint8_t* t = pixels.texel<uint8_t>(x, y);
            wrong += t[0] != ((x * 7 + 5) & 255) || t[1] != ((y * 13) & 255) || t[2] != ((x ^ y) & 255);
        }
    EXPECT_EQ(wrong, 0u);
}

TEST_F(GpuTest, UnboundShaderBindingIsAnErrorNamingPassShaderAndBinding) {
    const std::string e =
        errorOf(context(), [](PassContext& pc, const gpu::ComputePipeline& p, TextureHandle) {
            pc.bindPipeline(p).pushConstants(kParams).commit();
        });
    expectNames(e, {"pass 'pattern'", "shader 'test_pattern.comp'", "binding 'outImage'", "not bound"});
}

TEST_F(GpuTest, BindingANameTheShaderLacksIsAnErrorListingItsBindings) {
    const std::string e =
        errorOf(context(), [](PassContext& pc, const gpu::ComputePipeline& p, TextureHandle target) {
            pc.bindPipeline(p).bind("outImage", target).bind("sceneColor", target);
        });
    expectNames(e, {"pass 'pattern'", "shader 'test_pattern.comp'", "'sceneColor'", "does not declare",
                    "outImage (binding 0, storage image)"});
}

TEST_F(GpuTest, BindingOfTheWrongTypeIsAnError) {
    auto& ctx = context();
    // A buffer on an image binding.
    {
        gpu::Image out = makeTarget(ctx);
        const gpu::ComputePipeline pattern(ctx, glint::testing::testShader("test_pattern.comp"), {},
                                           "test_pattern.comp");
        RenderGraph g({kSize, kSize});
        auto target = g.importTexture("target", out, ImportedState::leftForTransferRead());
        auto buffer = g.createBuffer("numbers", {64});
        g.addPass(
            "pattern", PassKind::Compute,
            [&](PassBuilder& b) {
                target = b.writeStorage(target);
                buffer = b.write(buffer, Access::StorageWrite);
            },
            [&, buffer](PassContext& pc) { pc.bindPipeline(pattern).bind("outImage", buffer); });
        GraphExecutor executor(ctx);
        try {
            executor.execute(g);
            FAIL() << "a buffer on an image binding must throw";
        } catch (const Error& e) {
            expectNames(e.what(), {"pass 'pattern'", "binding 'outImage'", "bound to a buffer"});
        }
    }
    // A texture the pass only samples, on a storage-image binding.
    {
        gpu::Image out = makeTarget(ctx);
        const glint::testing::TestPipelines fill(ctx);
        const gpu::ComputePipeline pattern(ctx, glint::testing::testShader("test_pattern.comp"), {},
                                           "test_pattern.comp");
        RenderGraph g({kSize, kSize});
        auto target = g.importTexture("target", out, ImportedState::leftForTransferRead());
        auto input = glint::testing::addPatternPass(
            g, fill.pattern, g.createTexture("input", {VK_FORMAT_R8G8B8A8_UNORM}), 1, "fill");
        g.addPass(
            "pattern", PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(input);
                target = b.writeStorage(target);
            },
            [&, input](PassContext& pc) { pc.bindPipeline(pattern).bind("outImage", input); });
        GraphExecutor executor(ctx);
        try {
            executor.execute(g);
            FAIL() << "a sampled texture on a storage-image binding must throw";
        } catch (const Error& e) {
            expectNames(e.what(), {"pass 'pattern'", "shader 'test_pattern.comp'", "binding 'outImage'",
                                   "storage image", "sampled-read"});
        }
    }
}

TEST_F(GpuTest, PushConstantsOfTheWrongSizeAreAnError) {
    const std::string e =
        errorOf(context(), [](PassContext& pc, const gpu::ComputePipeline& p, TextureHandle target) {
            const uint32_t seedOnly = 5;
            pc.bindPipeline(p).bind("outImage", target).pushConstants(seedOnly);
        });
    expectNames(e, {"pass 'pattern'", "shader 'test_pattern.comp'", "4 bytes", "12 bytes"});
}
