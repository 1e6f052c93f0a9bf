#include "ssr/ssr_pass.h"

#include "common/depth_input.h"
#include "common/environment_map.h"
#include "common/formats.h"
#include "core/error.h"
#include "gpu/context.h"
#include "graph/pass_context.h"

#include <cmath>
#include <optional>

namespace glint::passes {

using namespace graph;

namespace {

// Mirrors the push constants of shaders/include/ssr_main.glsl.
struct SsrParams {
    int32_t maxIterations;
    float maxThickness;
    float minAdvance;
    float maxRoughness;
    float edgeFade;
    float maxDistance;
    float distanceFade;
    float towardCameraFade;
    float mirrorRoughness;
    uint32_t frameIndex;
};

constexpr VkDeviceSize kStatisticsBytes = sizeof(SsrStatistics);
constexpr uint32_t kCompositeEnvironmentBinding = 7; // ssr_composite.comp's GLINT_ENVIRONMENT_BINDING

// The images the trace pass writes.
struct TraceTargets {
    TextureHandle reflection, hits;
};

void dispatchFor(VkCommandBuffer cmd, Extent e, uint32_t groupWidth = 8, uint32_t groupHeight = 8) {
    vkCmdDispatch(cmd, (e.width + groupWidth - 1) / groupWidth, (e.height + groupHeight - 1) / groupHeight,
                  1);
}

} // namespace

void validateSettings(const SsrSettings& s) {
    if (s.hizStopLevel < 0 || s.hizStartLevel < s.hizStopLevel)
        throw Error("SSR pass: Hi-Z levels need 0 <= hizStopLevel <= hizStartLevel");
    if (s.maxIterations < 1)
        throw Error("SSR pass: maxIterations must be at least 1 (got " + std::to_string(s.maxIterations) +
                    ")");
    if (!(s.maxThickness > 0.0f) || !std::isfinite(s.maxThickness))
        throw Error("SSR pass: maxThickness must be a positive number");
    if (!(s.edgeFade >= 0.0f && s.edgeFade <= 0.5f)) // also rejects NaN
        throw Error("SSR pass: edgeFade must be within [0, 0.5]");
    if (!(s.minAdvance >= 0.0f) || s.minAdvance > 64.0f)
        throw Error("SSR pass: minAdvance must be within [0, 64] pixels");
    if (!(s.maxRoughness >= 0.0f && s.maxRoughness <= 1.0f))
        throw Error("SSR pass: maxRoughness must be within [0, 1]");
    if (!(s.distanceFade >= 0.0f && s.distanceFade <= 1.0f))
        throw Error("SSR pass: distanceFade must be within [0, 1]");
    if (s.distanceFade > 0.0f && !(s.maxDistance > 0.0f && std::isfinite(s.maxDistance)))
        throw Error("SSR pass: maxDistance must be a positive number when distanceFade is on");
    if (!(s.towardCameraFade >= 0.0f && s.towardCameraFade <= 1.0f))
        throw Error("SSR pass: towardCameraFade must be within [0, 1]");
    const SsrGlossy& g = s.glossy;
    if (!(g.mirrorRoughness >= 0.0f && g.mirrorRoughness <= 1.0f))
        throw Error("SSR pass: glossy.mirrorRoughness must be within [0, 1]");
    if (g.maxHistory < 1 || g.maxHistory > 255)
        throw Error("SSR pass: glossy.maxHistory must be within [1, 255] frames");
    if (!(g.clampSigma > 0.0f && g.clampSigma <= 16.0f))
        throw Error("SSR pass: glossy.clampSigma must be within (0, 16]");
    if (!(g.denoiseRadius >= 0.0f && g.denoiseRadius <= 32.0f))
        throw Error("SSR pass: glossy.denoiseRadius must be within [0, 32] pixels");
    if (!(g.jumpDistance > 0.0f) || !std::isfinite(g.jumpDistance))
        throw Error("SSR pass: glossy.jumpDistance must be a positive number");
    if (!(g.jumpAngle > 0.0f && g.jumpAngle <= 180.0f))
        throw Error("SSR pass: glossy.jumpAngle must be within (0, 180] degrees");
    if (s.glossyView() && !g.enabled)
        throw Error(std::string("SSR pass: the '") + viewName(s.view) + "' view needs glossy reflections on");
    if (s.linearBatch != 2 && s.linearBatch != 4)
        throw Error("SSR pass: linearBatch must be 2 or 4 (got " + std::to_string(s.linearBatch) + ")");
    if (s.minTraceOccupancy > 128)
        throw Error("SSR pass: minTraceOccupancy must be within [0, 128] lanes (got " +
                    std::to_string(s.minTraceOccupancy) + ")");
}

SsrPass::SsrPass(gpu::Context& context) : context_(context), tiles_(context), upsampler_(context) {}
SsrPass::~SsrPass() = default;

const gpu::ComputePipeline& SsrPass::tracePipeline(const SsrSettings& settings, bool instrumented) {
    const uint32_t tracer = static_cast<uint32_t>(settings.tracer);
    const bool hiz = settings.tracer == SsrTracer::HiZ;
    // Everything that makes a different pipeline is part of the cache key (workgroup sides
    // <= 1024: 11 bits each; bits 61-63 are the other pipelines').
    const uint64_t key =
        uint64_t(tracer) | (instrumented ? 0x10u : 0u) | (settings.traceTowardCamera ? 0x20u : 0u) |
        (settings.thicknessMode == SsrThickness::ViewSpace ? 0x40u : 0u) |
        (settings.rejectBackFaces ? 0x80u : 0u) | (settings.glossy.enabled ? 1ull << 59 : 0ull) |
        (hiz ? (uint64_t(settings.hizStartLevel) << 8 | uint64_t(settings.hizStopLevel) << 16) : 0ull) |
        (settings.refineHits ? 1ull << 24 : 0ull) | (settings.classifyTiles ? 1ull << 25 : 0ull) |
        (settings.linearBatch == 2 ? 1ull << 26 : 0ull) | (settings.halfResolution ? 1ull << 27 : 0ull) |
        uint64_t(settings.minTraceOccupancy) << 28 | uint64_t(settings.workgroupWidth) << 36 |
        uint64_t(settings.workgroupHeight) << 47 | (settings.crossingTest ? 1ull << 58 : 0ull);
    auto& slot = pipelines_[key];
    if (!slot) {
        std::vector<gpu::DescriptorBinding> bindings{
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},         {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
            {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
            {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},          {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}};
        if (instrumented) {
            bindings.push_back({6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
            bindings.push_back({7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
        }
        if (settings.classifyTiles)
            bindings.push_back({9, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
        const std::string shader = std::string(settings.classifyTiles ? "ssr_tiled" : "ssr") +
                                   (instrumented ? "_instrumented.comp" : ".comp");
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, shader, bindings, sizeof(SsrParams),
            std::vector<gpu::SpecializationConstant>{
                {0, tracer},
                {1, uint32_t(settings.hizStartLevel)},
                {2, uint32_t(settings.hizStopLevel)},
                {3, settings.traceTowardCamera ? 1u : 0u},
                {4, settings.workgroupWidth},
                {5, settings.workgroupHeight},
                {6, settings.thicknessMode == SsrThickness::ViewSpace ? 1u : 0u},
                {7, settings.rejectBackFaces ? 1u : 0u},
                {8, settings.refineHits ? 1u : 0u},
                {9, settings.minTraceOccupancy},
                {10, settings.linearBatch},
                {11, settings.halfResolution ? 1u : 0u},
                {12, settings.crossingTest ? 1u : 0u},
                {13, settings.glossy.enabled ? 1u : 0u}});
    }
    return *slot;
}

const gpu::ComputePipeline& SsrPass::compositePipeline(SsrComposite mode, const EnvironmentMap* environment) {
    auto& slot = pipelines_[(1ull << 63) | (environment ? 1ull << 32 : 0) | static_cast<uint64_t>(mode)];
    if (!slot) {
        std::vector<gpu::DescriptorBinding> bindings{
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},         {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
            {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
            {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
            {6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
        for (const gpu::DescriptorBinding& b : environmentBindings(kCompositeEnvironmentBinding))
            bindings.push_back(b);
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, "ssr_composite.comp", bindings, 0,
            std::vector<gpu::SpecializationConstant>{{0, mode == SsrComposite::ArticleAdd ? 1u : 0u},
                                                     environmentConstant(environment)});
    }
    return *slot;
}

const gpu::ComputePipeline& SsrPass::debugViewPipeline(SsrView view) {
    auto& slot = pipelines_[(1ull << 62) | static_cast<uint64_t>(view)];
    if (!slot)
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, "ssr_debug_view.comp",
            std::vector<gpu::DescriptorBinding>{{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
            0, std::vector<gpu::SpecializationConstant>{{0, view == SsrView::HitMask ? 1u : 2u}});
    return *slot;
}

const gpu::ComputePipeline& SsrPass::depthConversionPipeline() {
    auto& slot = pipelines_[0x200u];
    if (!slot) // the Hi-Z level-0 shader with its reversed-Z constant: stores 1 - depth
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, "hiz_copy.comp",
            std::vector<gpu::DescriptorBinding>{{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
            0, std::vector<gpu::SpecializationConstant>{{0, 1u}});
    return *slot;
}

SsrOutputs SsrPass::addTo(RenderGraph& graph, const SsrInputs& inputs, const SsrSettings& settings) {
    if (settings.glossyView())
        throw Error(std::string("SSR pass: the '") + viewName(settings.view) +
                    "' view is the glossy chain's: use SsrChain (common/ssr_chain.h)");
    const SsrTrace traced = trace(graph, inputs, settings);
    const TextureHandle color = composite(graph, inputs, traced, traced.reflection, settings);
    return present(graph, inputs, traced, traced.reflection, color, settings);
}

SsrTrace SsrPass::trace(RenderGraph& graph, const SsrInputs& inputs, const SsrSettings& settings) {
    validateSettings(settings);
    checkDepthInput(graph, inputs.depth, "SSR pass");
    const SsrCameraUniforms camera = ssrCameraUniforms(inputs.camera);
    SsrInputs in = inputs;
    if (in.camera.depth == DepthConvention::Reversed) {
        // The tracers compare depths in the standard convention only: trace a flipped copy.
        const gpu::ComputePipeline& convert = depthConversionPipeline();
        TextureHandle standard = graph.createTexture("ssr-depth-standard", {VK_FORMAT_R32_SFLOAT});
        graph.addPass(
            "ssr-depth-standard", PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(in.depth);
                standard = b.writeStorage(standard);
            },
            [&convert, depth = in.depth, standard](PassContext& ctx) {
                vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, convert.handle());
                gpu::DescriptorWriter()
                    .sampledImage(0, ctx.view(depth), ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                                  VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                    .storageImage(1, ctx.view(standard))
                    .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, convert.layout());
                dispatchFor(ctx.cmd(), ctx.extent(standard));
            });
        in.depth = standard;
    }
    const bool hiz = settings.tracer == SsrTracer::HiZ;
    if (hiz && !in.hiz.valid())
        throw Error("SSR pass: the 'hiz' tracer needs SsrInputs::hiz (add the Hi-Z pass: HiZPass::addTo)");
    if (settings.composite == SsrComposite::Fresnel && !in.specular.valid())
        throw Error(
            "SSR pass: the Fresnel composite needs SsrInputs::specular (the lighting or forward pass's "
            "specular output)");
    const bool instrumented = settings.instrumented();
    const gpu::ComputePipeline& trace = tracePipeline(settings, instrumented);

    SsrOutputs out;
    out.reflection = graph.createTexture("ssr-reflection", {kSceneColorFormat});
    BufferHandle statistics;
    if (instrumented) {
        out.hits = graph.createTexture("ssr-hits", {VK_FORMAT_R32G32B32A32_SFLOAT});
        statistics = graph.createBuffer("ssr-statistics", {kStatisticsBytes});
        graph.addPass(
            "ssr-statistics-clear", PassKind::Transfer,
            [&](PassBuilder& b) { statistics = b.write(statistics, Access::TransferDst); },
            [statistics](PassContext& ctx) {
                vkCmdFillBuffer(ctx.cmd(), ctx.buffer(statistics), 0, kStatisticsBytes, 0);
            });
    }
    // What the trace writes: the outputs, or at half resolution half-size images that the
    // upsample brings to the outputs.
    const Extent screen = graph.desc().outputExtent;
    const bool half = settings.halfResolution;
    const Extent traceSize = half ? Extent{(screen.width + 1) / 2, (screen.height + 1) / 2} : screen;
    TraceTargets target{out.reflection, out.hits};
    if (half) {
        const TextureSize size = TextureSize::absolute(traceSize.width, traceSize.height);
        target.reflection = graph.createTexture("ssr-reflection-half", {kSceneColorFormat, size});
        if (instrumented)
            target.hits = graph.createTexture("ssr-hits-half", {VK_FORMAT_R32G32B32A32_SFLOAT, size});
    }
    std::optional<SsrTileList> tileList;
    if (settings.classifyTiles) {
        SsrTileClassification classification{
            in.normalMask,           target.reflection,        target.hits,          traceSize, half,
            settings.workgroupWidth, settings.workgroupHeight, settings.maxRoughness};
        tileList = tiles_.addTo(graph, classification);
        target.reflection = classification.reflection;
        target.hits = classification.hits;
        out.tiles = *tileList;
    }
    const SsrParams params{settings.maxIterations, settings.maxThickness,     settings.minAdvance,
                           settings.maxRoughness,  settings.edgeFade,         settings.maxDistance,
                           settings.distanceFade,  settings.towardCameraFade, settings.glossy.mirrorRoughness,
                           in.camera.frameIndex};
    graph.addPass(
        "ssr", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.sceneColor);
            b.sample(in.depth);
            b.sample(in.normalMask);
            if (hiz)
                b.sample(in.hiz);
            // Tiled, the trace writes the listed tiles only: the rest is the classification's.
            target.reflection =
                tileList ? b.readWriteStorage(target.reflection) : b.writeStorage(target.reflection);
            if (instrumented) {
                target.hits = tileList ? b.readWriteStorage(target.hits) : b.writeStorage(target.hits);
                statistics = b.write(statistics, Access::StorageReadWrite);
            }
            if (tileList) {
                b.read(tileList->arguments, Access::IndirectRead);
                b.read(tileList->tiles, Access::StorageRead);
            }
        },
        [&trace, in, target, statistics, params, camera, instrumented, hiz, tileList,
         groupW = settings.workgroupWidth, groupH = settings.workgroupHeight](PassContext& ctx) {
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            const UploadedRange cameraData = ctx.uploadUniform(camera);
            gpu::DescriptorWriter w;
            w.uniformBuffer(0, cameraData.buffer, cameraData.offset, cameraData.size)
                .sampledImage(1, ctx.view(in.sceneColor), nearest, ro)
                .sampledImage(2, ctx.view(in.depth), nearest, ro)
                .sampledImage(3, ctx.view(in.normalMask), nearest, ro)
                .storageImage(5, ctx.view(target.reflection))
                // Linear tracers never read binding 8; the depth buffer stands in for the pyramid.
                .sampledImage(8, ctx.view(hiz ? in.hiz : in.depth), nearest, ro);
            if (instrumented)
                w.storageImage(6, ctx.view(target.hits))
                    .storageBuffer(7, ctx.buffer(statistics), 0, kStatisticsBytes);
            if (tileList)
                w.storageBuffer(9, ctx.buffer(tileList->tiles), 0, VK_WHOLE_SIZE);
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, trace.handle());
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, trace.layout());
            vkCmdPushConstants(ctx.cmd(), trace.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params),
                               &params);
            if (tileList)
                vkCmdDispatchIndirect(ctx.cmd(), ctx.buffer(tileList->arguments), 0);
            else
                dispatchFor(ctx.cmd(), ctx.extent(target.reflection), groupW, groupH);
        });
    if (half) {
        SsrUpsample upsample{in.depth,       in.normalMask, target.reflection,     target.hits,
                             out.reflection, out.hits,      settings.maxRoughness, camera};
        upsampler_.addTo(graph, upsample);
        out.reflection = upsample.reflection;
        out.hits = upsample.hits;
    } else {
        out.reflection = target.reflection;
        out.hits = target.hits;
    }

    return {out.reflection, out.hits, statistics, in.depth, camera, out.tiles};
}

TextureHandle SsrPass::composite(RenderGraph& graph, const SsrInputs& inputs, const SsrTrace& traced,
                                 TextureHandle reflection, const SsrSettings& settings) {
    const bool fresnel = settings.composite == SsrComposite::Fresnel;
    SsrInputs in = inputs;
    in.depth = traced.depth;
    const SsrCameraUniforms camera = traced.camera;
    SsrOutputs out;
    out.reflection = reflection;
    const gpu::ComputePipeline& composite = compositePipeline(settings.composite, in.environment);
    out.color = graph.createTexture("ssr-color", {kSceneColorFormat});
    graph.addPass(
        "ssr-composite", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(in.sceneColor);
            b.sample(in.depth);
            b.sample(in.normalMask);
            if (fresnel)
                b.sample(in.specular);
            b.readStorage(out.reflection);
            out.color = b.writeStorage(out.color);
        },
        [&composite, in, out, fresnel, camera](PassContext& ctx) {
            const UploadedRange cameraData = ctx.uploadUniform(camera);
            const VkSampler nearest = ctx.gpu().sampler(gpu::SamplerKind::NearestClamp);
            const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
            vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, composite.handle());
            gpu::DescriptorWriter w;
            w.uniformBuffer(0, cameraData.buffer, cameraData.offset, cameraData.size)
                .sampledImage(1, ctx.view(in.sceneColor), nearest, ro)
                .sampledImage(2, ctx.view(in.depth), nearest, ro)
                .sampledImage(3, ctx.view(in.normalMask), nearest, ro)
                // The article's composite never reads the specular weight; scene colour stands in.
                .sampledImage(4, ctx.view(fresnel ? in.specular : in.sceneColor), nearest, ro)
                .storageImage(5, ctx.view(out.reflection))
                .storageImage(6, ctx.view(out.color));
            // Without a map the composite never reads these bindings; scene colour stands in.
            bindEnvironment(w, kCompositeEnvironmentBinding, in.environment, ctx.view(in.sceneColor),
                            nearest);
            w.push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, composite.layout());
            dispatchFor(ctx.cmd(), ctx.extent(out.color));
        });
    return out.color;
}

SsrOutputs SsrPass::present(RenderGraph& graph, const SsrInputs& inputs, const SsrTrace& traced,
                            TextureHandle reflection, TextureHandle color, const SsrSettings& settings) {
    const SsrInputs& in = inputs;
    const bool instrumented = settings.instrumented();
    BufferHandle statistics = traced.statistics;
    SsrOutputs out{color, reflection, traced.hits};
    out.tiles = traced.tiles;
    if (instrumented && in.statisticsReadback.valid()) {
        BufferHandle readback = in.statisticsReadback;
        graph.addPass(
            "ssr-statistics-readback", PassKind::Transfer,
            [&](PassBuilder& b) {
                b.read(statistics, Access::TransferSrc);
                readback = b.write(readback, Access::TransferDst);
            },
            [statistics, readback](PassContext& ctx) {
                const VkBufferCopy region{0, 0, kStatisticsBytes};
                vkCmdCopyBuffer(ctx.cmd(), ctx.buffer(statistics), ctx.buffer(readback), 1, &region);
            });
    }

    if (settings.view == SsrView::Reflection) {
        out.color = out.reflection; // its alpha (confidence) is not shown
    } else if (settings.view == SsrView::HitMask || settings.view == SsrView::Steps) {
        const gpu::ComputePipeline& view = debugViewPipeline(settings.view);
        TextureHandle shown =
            graph.createTexture(std::string("ssr-view-") + viewName(settings.view), {kSceneColorFormat});
        graph.addPass(
            "ssr-debug-view", PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(in.sceneColor);
                b.readStorage(out.hits);
                b.read(statistics, Access::StorageRead);
                shown = b.writeStorage(shown);
            },
            [&view, in, out, statistics, shown](PassContext& ctx) {
                vkCmdBindPipeline(ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, view.handle());
                gpu::DescriptorWriter()
                    .sampledImage(0, ctx.view(in.sceneColor),
                                  ctx.gpu().sampler(gpu::SamplerKind::NearestClamp),
                                  VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL)
                    .storageImage(1, ctx.view(out.hits))
                    .storageImage(2, ctx.view(shown))
                    .storageBuffer(3, ctx.buffer(statistics), 0, kStatisticsBytes)
                    .push(ctx.gpu(), ctx.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE, view.layout());
                dispatchFor(ctx.cmd(), ctx.extent(shown));
            });
        out.color = shown;
    }
    return out;
}

} // namespace glint::passes
