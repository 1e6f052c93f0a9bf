// SSR on depth buffers as host renderers hand them over: reversed-Z (the camera says so)
// and D24S8 / D16 formats. The inputs are the temple's captured targets, uploaded by the
// graph into images of the format under test; every variant must give the image the
// standard D32 input gives (within the precision the format keeps).
#include "common/formats.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "gpu_test.h"
#include "graph/pass_context.h"
#include "render_helpers.h"
#include "scene/builtin_scenes.h"
#include "test_passes.h"

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace glint;
using namespace glint::graph;
using glint::testing::GpuTest;

namespace {

constexpr uint32_t kW = 160, kH = 90;

struct Upload {
    std::unique_ptr<gpu::Buffer> staging;
    std::unique_ptr<gpu::Image> image;
};

Upload makeUpload(gpu::Context& ctx, const char* name, VkFormat format, const std::vector<uint8_t>& bytes) {
    Upload u;
    u.staging = std::make_unique<gpu::Buffer>(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                              gpu::MemoryUsage::Upload);
    u.staging->upload(bytes.data(), bytes.size());
    u.image = std::make_unique<gpu::Image>(
        ctx, gpu::ImageDesc{name, format, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    return u;
}

// The graph copies the staging buffer into the image (depth aspect for depth formats).
TextureHandle addUpload(RenderGraph& g, const std::string& name, Upload& u) {
    ImportedState state;
    state.hasContent = false;
    state.finalLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
    auto image = g.importTexture(name, *u.image, state);
    auto staging = g.importBuffer(name + "-staging", *u.staging, ImportedState::hostWritten());
    g.addPass(
        "upload-" + name, PassKind::Transfer,
        [&](PassBuilder& b) {
            b.read(staging, Access::TransferSrc);
            image = b.copyDestination(image);
        },
        [staging, image](PassContext& pc) {
            VkBufferImageCopy region{};
            const VkFormat format = pc.image(image).desc().format;
            const bool depth = format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
                               format == VK_FORMAT_D16_UNORM;
            region.imageSubresource = {depth ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT)
                                             : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT),
                                       0, 0, 1};
            region.imageExtent = {kW, kH, 1};
            vkCmdCopyBufferToImage(pc.cmd(), pc.buffer(staging), pc.image(image).handle(),
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    return image;
}

// Depth texels of `format` from float depths, optionally reversed (1 - d).
std::vector<uint8_t> depthBytes(const gpu::HostImage& depth, VkFormat format, bool reversed) {
    std::vector<uint8_t> out;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            float d = *depth.texel<float>(x, y);
            if (reversed)
                d = 1.0f - d;
            if (format == VK_FORMAT_D32_SFLOAT) {
                const auto* b = reinterpret_cast<const uint8_t*>(&d);
                out.insert(out.end(), b, b + 4);
            } else if (format == VK_FORMAT_D24_UNORM_S8_UINT) {
                const uint32_t v = uint32_t(std::lround(double(d) * 16777215.0)); // low 24 bits
                const auto* b = reinterpret_cast<const uint8_t*>(&v);
                out.insert(out.end(), b, b + 4);
            } else {
                const uint16_t v = uint16_t(std::lround(double(d) * 65535.0));
                const auto* b = reinterpret_cast<const uint8_t*>(&v);
                out.insert(out.end(), b, b + 2);
            }
        }
    return out;
}

const glint::testing::RenderResult& temple(gpu::Context& ctx) {
    static const glint::testing::RenderResult r = [&] {
        glint::testing::RenderOptions o;
        o.width = kW;
        o.height = kH;
        o.ssr = passes::SsrSettings{};
        o.capture = true;
        return glint::testing::renderScene(ctx, scene::makeTempleScene(), o);
    }();
    return r;
}

// SSR (linear-v2) on the captured colour and normals with the given depth input; returns
// the SSR colour (RGBA16F).
gpu::HostImage traceWith(gpu::Context& ctx, VkFormat depthFormat, passes::DepthConvention convention,
                         bool reversedData) {
    const glint::testing::RenderResult& r = temple(ctx);
    Upload color = makeUpload(ctx, "scene-color", passes::kSceneColorFormat, r.sceneColor.bytes);
    Upload normals = makeUpload(ctx, "normal-mask", passes::kNormalMaskFormat, r.normalMask.bytes);
    Upload depth = makeUpload(ctx, "depth", depthFormat, depthBytes(r.depth, depthFormat, reversedData));
    gpu::Image result(ctx, {"ssr-result", passes::kSceneColorFormat, kW, kH, 1, 1,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    RenderGraph g({kW, kH});
    passes::SsrPass::Inputs in;
    in.sceneColor = addUpload(g, "scene-color", color);
    in.normalMask = addUpload(g, "normal-mask", normals);
    in.depth = addUpload(g, "depth", depth);
    in.camera = passes::ssrCamera(r.uniforms);
    in.camera.depth = convention;
    if (convention == passes::DepthConvention::Reversed) { // the projection that made reversed depth
        glm::mat4 flip(1.0f);
        flip[2][2] = -1.0f;
        flip[3][2] = 1.0f;
        in.camera.projection = flip * in.camera.projection;
    }
    passes::SsrPass ssr(ctx);
    passes::SsrSettings settings; // glint's tracer; the article's additive composite needs no specular input
    settings.composite = passes::SsrComposite::ArticleAdd;
    const TextureHandle traced = ssr.addTo(g, in, settings).color;
    auto out = g.importTexture("ssr-result", result, ImportedState::leftForTransferRead());
    glint::testing::addCopyOut(g, traced, out);
    GraphExecutor executor(ctx);
    executor.execute(g);
    return gpu::readImage(ctx, result, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

std::size_t differingTexels(const gpu::HostImage& a, const gpu::HostImage& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.bytes.size(); i += a.bytesPerTexel)
        n += std::memcmp(&a.bytes[i], &b.bytes[i], a.bytesPerTexel) != 0;
    return n;
}

} // namespace

TEST_F(GpuTest, SsrOnReversedDepthMatchesStandardDepth) {
    const auto standard =
        traceWith(context(), VK_FORMAT_D32_SFLOAT, passes::DepthConvention::Standard, false);
    const auto reversed = traceWith(context(), VK_FORMAT_D32_SFLOAT, passes::DepthConvention::Reversed, true);
    const auto& r = temple(context());
    ASSERT_GT(differingTexels(standard, r.sceneColor), 2000u) << "SSR must change the reflective pixels";
    // 1 - (1 - d) is not always d in float: a few rays may decide differently.
    EXPECT_LE(differingTexels(standard, reversed), kW * kH / 200) << "more than 0.5 % of pixels differ";
    std::printf("[ depth ] reversed-Z D32: %zu of %u pixels differ from standard D32\n",
                differingTexels(standard, reversed), kW * kH);
    // Not a test that cannot fail: the same reversed data read as standard depth is wrong.
    const auto misread = traceWith(context(), VK_FORMAT_D32_SFLOAT, passes::DepthConvention::Standard, true);
    EXPECT_GT(differingTexels(standard, misread), 500u);
}

TEST_F(GpuTest, SsrOnD24S8AndD16DepthMatchesD32) {
    const auto d32 = traceWith(context(), VK_FORMAT_D32_SFLOAT, passes::DepthConvention::Standard, false);
    const auto d24 =
        traceWith(context(), VK_FORMAT_D24_UNORM_S8_UINT, passes::DepthConvention::Standard, false);
    EXPECT_LE(differingTexels(d32, d24), kW * kH / 100) << "D24S8: more than 1 % of pixels differ";
    const auto d24reversed =
        traceWith(context(), VK_FORMAT_D24_UNORM_S8_UINT, passes::DepthConvention::Reversed, true);
    EXPECT_LE(differingTexels(d32, d24reversed), kW * kH / 100) << "reversed D24S8: more than 1 % differ";
    std::printf("[ depth ] D24S8: %zu, reversed D24S8: %zu of %u pixels differ from D32\n",
                differingTexels(d32, d24), differingTexels(d32, d24reversed), kW * kH);
    // D16 keeps 16 bits: the tracer runs on it, with visibly coarser hits.
    const auto d16 = traceWith(context(), VK_FORMAT_D16_UNORM, passes::DepthConvention::Standard, false);
    EXPECT_LE(differingTexels(d32, d16), kW * kH / 10) << "D16: more than 10 % of pixels differ";
    std::printf("[ depth ] D16: %zu of %u pixels differ from D32\n", differingTexels(d32, d16), kW * kH);
}

TEST_F(GpuTest, SsrRejectsAColorTextureAsDepthByName) {
    RenderGraph g({kW, kH});
    passes::SsrPass::Inputs in;
    in.sceneColor = g.createTexture("color", {passes::kSceneColorFormat});
    in.normalMask = g.createTexture("normals", {passes::kNormalMaskFormat});
    in.depth = g.createTexture("not-depth", {VK_FORMAT_R8G8B8A8_UNORM});
    in.camera.width = kW;
    in.camera.height = kH;
    passes::SsrPass ssr(context());
    try {
        ssr.addTo(g, in, passes::SsrSettings{});
        FAIL() << "a colour texture is not a depth input";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'not-depth'"), std::string::npos) << e.what();
    }
}
