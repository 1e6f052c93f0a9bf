#include "sample_graphs.h"

#include "graph_fixtures.h"

namespace glint::testing {

using namespace graph;

namespace {
constexpr VkFormat kSceneColor = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kNormalMask = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;
} // namespace

GraphDesc sampleFrame(const SampleFrameOptions& o, Extent extent) {
    RenderGraph g(extent);
    // samples/common/sample_app.cpp: imports.
    // Buffers imported from gpu::Buffer objects there; made imports in the returned desc.
    auto uniforms = g.createBuffer("frame-uniforms", {256});
    auto output =
        g.importTexture("output", VK_FORMAT_R8G8B8A8_SRGB, extent, 1, ImportedState::leftForTransferRead());
    TextureHandle sceneColor, depth, normalMask;
    if (o.deferred) { // gbuffer_pass.cpp, lighting_pass.cpp
        auto albedo = g.createTexture("gbuffer-albedo", {VK_FORMAT_R8G8B8A8_SRGB});
        auto material = g.createTexture("gbuffer-material", {VK_FORMAT_R8G8B8A8_UNORM});
        normalMask = g.createTexture("normal-mask", {kNormalMask});
        depth = g.createTexture("depth", {kDepth});
        g.addPass(
            "gbuffer", PassKind::Graphics,
            [&](PassBuilder& b) {
                b.read(uniforms, Access::UniformRead);
                albedo = b.colorAttachment(albedo, ClearValue::rgba(0, 0, 0, 0));
                material = b.colorAttachment(material, ClearValue::rgba(0, 0, 0, 0));
                normalMask = b.colorAttachment(normalMask, ClearValue::rgba(0, 0, 0, 0));
                depth = b.depthAttachment(depth, ClearValue::depthValue(1.0f));
            },
            noop);
        sceneColor = g.createTexture("scene-color", {kSceneColor});
        g.addPass(
            "lighting", PassKind::Graphics,
            [&](PassBuilder& b) {
                b.read(uniforms, Access::UniformRead);
                b.sample(albedo);
                b.sample(material);
                b.sample(normalMask);
                b.sample(depth);
                sceneColor = b.colorAttachment(sceneColor);
            },
            noop);
    } else { // forward_pass.cpp, normal_mask_pass.cpp
        sceneColor = g.createTexture("scene-color", {kSceneColor});
        depth = g.createTexture("depth", {kDepth});
        g.addPass(
            "forward", PassKind::Graphics,
            [&](PassBuilder& b) {
                b.read(uniforms, Access::UniformRead);
                sceneColor = b.colorAttachment(sceneColor, ClearValue::rgba(0.1f, 0.1f, 0.1f, 1));
                depth = b.depthAttachment(depth, ClearValue::depthValue(1.0f));
            },
            noop);
        if (o.ssr) {
            normalMask = g.createTexture("normal-mask", {kNormalMask});
            g.addPass(
                "normal-mask", PassKind::Graphics,
                [&](PassBuilder& b) {
                    b.read(uniforms, Access::UniformRead);
                    b.depthReadOnly(depth);
                    normalMask = b.colorAttachment(normalMask, ClearValue::rgba(0, 0, 0, 0));
                },
                noop);
        }
    }
    TextureHandle shown = sceneColor;
    if (o.ssr) { // hiz_pass.cpp, ssr_pass.cpp
        TextureHandle hiz;
        if (o.hiz) {
            hiz = g.createTexture("hiz", {VK_FORMAT_R32_SFLOAT, TextureSize::relative(), kAllMips});
            const uint32_t levels = textureMips(g.desc(), g.desc().resources[hiz.id]);
            g.addPass(
                "hiz-mip0", PassKind::Compute,
                [&](PassBuilder& b) {
                    b.sample(depth);
                    hiz = b.writeStorage(hiz, SubresourceRange::mip(0));
                },
                noop);
            for (uint32_t mip = 1; mip < levels; ++mip)
                g.addPass(
                    "hiz-mip" + std::to_string(mip), PassKind::Compute,
                    [&](PassBuilder& b) {
                        b.readStorage(hiz, SubresourceRange::mip(mip - 1));
                        hiz = b.writeStorage(hiz, SubresourceRange::mip(mip));
                    },
                    noop);
        }
        auto color = g.createTexture("ssr-color", {kSceneColor});
        TextureHandle hits;
        BufferHandle statistics;
        if (o.instrumented) {
            hits = g.createTexture("ssr-hits", {VK_FORMAT_R32G32B32A32_SFLOAT});
            statistics = g.createBuffer("ssr-statistics", {64});
            g.addPass(
                "ssr-statistics-clear", PassKind::Transfer,
                [&](PassBuilder& b) { statistics = b.write(statistics, Access::TransferDst); }, noop);
        }
        g.addPass(
            "ssr", PassKind::Compute,
            [&](PassBuilder& b) {
                b.read(uniforms, Access::UniformRead);
                b.sample(sceneColor);
                b.sample(depth);
                b.sample(normalMask);
                if (o.hiz)
                    b.sample(hiz);
                color = b.writeStorage(color);
                if (o.instrumented) {
                    hits = b.writeStorage(hits);
                    statistics = b.write(statistics, Access::StorageReadWrite);
                }
            },
            noop);
        shown = color;
        if (o.instrumented) {
            auto readback = g.createBuffer("ssr-statistics-out", {64}); // host-read import
            g.addPass(
                "ssr-statistics-readback", PassKind::Transfer,
                [&](PassBuilder& b) {
                    b.read(statistics, Access::TransferSrc);
                    readback = b.write(readback, Access::TransferDst);
                },
                noop);
        }
        if (o.instrumented && o.hitMaskView) {
            auto view = g.createTexture("ssr-view-hitmask", {kSceneColor});
            g.addPass(
                "ssr-debug-view", PassKind::Compute,
                [&](PassBuilder& b) {
                    b.sample(sceneColor);
                    b.readStorage(hits);
                    b.read(statistics, Access::StorageRead);
                    view = b.writeStorage(view);
                },
                noop);
            shown = view;
        }
    }
    g.addPass( // composite_pass.cpp
        "composite", PassKind::Graphics,
        [&](PassBuilder& b) {
            b.sample(shown);
            output = b.colorAttachment(output);
        },
        noop);
    GraphDesc d = g.desc();
    for (ResourceDecl& r : d.resources) {
        if (r.name == "frame-uniforms") {
            r.imported = true;
            r.importedState = ImportedState::hostWritten();
        } else if (r.name == "ssr-statistics-out") {
            r.imported = true;
            r.importedState = ImportedState::readByHost();
        }
    }
    return d;
}

} // namespace glint::testing
