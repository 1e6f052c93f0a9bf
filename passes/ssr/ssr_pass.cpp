#include "ssr/ssr_pass.h"

#include "common/depth_input.h"
#include "common/environment_map.h"
#include "common/formats.h"
#include "common/frame_entries.h"
#include "core/error.h"
#include "gpu/context.h"
#include "graph/pass_context.h"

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

// The images the trace pass writes.
struct TraceTargets {
    TextureHandle reflection, hits;
};

void dispatchFor(VkCommandBuffer cmd, Extent e, uint32_t groupWidth = 8, uint32_t groupHeight = 8) {
    vkCmdDispatch(cmd, (e.width + groupWidth - 1) / groupWidth, (e.height + groupHeight - 1) / groupHeight,
                  1);
}

} // namespace

SsrPass::SsrPass(gpu::Context& context) : context_(context), tiles_(context), upsampler_(context) {}
SsrPass::~SsrPass() = default;

const gpu::ComputePipeline& SsrPass::tracePipeline(const SsrSettings& settings,
                                                   const EnvironmentMap* environment) const {
    const bool instrumented = settings.instrumented();
    const bool hitsOnly = !instrumented && settings.writesHits(); // the hit buffer without statistics
    const uint32_t tracer = static_cast<uint32_t>(settings.tracer);
    const bool hiz = settings.tracer == SsrTracer::HiZ;
    // Everything that makes a different pipeline is part of the cache key (workgroup sides
    // <= 1024: 11 bits each; bits 62-63 are the other pipelines').
    const uint64_t key =
        uint64_t(tracer) | (hitsOnly ? 0x4u : 0u) | (instrumented ? 0x10u : 0u) |
        (settings.traceTowardCamera ? 0x20u : 0u) |
        (settings.thicknessMode == SsrThickness::ViewSpace ? 0x40u : 0u) |
        (settings.rejectBackFaces ? 0x80u : 0u) | (settings.glossy.enabled ? 1ull << 59 : 0ull) |
        (hiz ? (uint64_t(settings.hizStartLevel) << 8 | uint64_t(settings.hizStopLevel) << 16) : 0ull) |
        (settings.refineHits ? 1ull << 24 : 0ull) | (settings.classifyTiles ? 1ull << 25 : 0ull) |
        (settings.linearBatch == 2 ? 1ull << 26 : 0ull) | (settings.halfResolution ? 1ull << 27 : 0ull) |
        uint64_t(settings.minTraceOccupancy) << 28 | uint64_t(settings.workgroupWidth) << 36 |
        uint64_t(settings.workgroupHeight) << 47 | (settings.crossingTest ? 1ull << 58 : 0ull) |
        (settings.depthPlaneTest ? 1ull << 60 : 0ull) | (environment ? 1ull << 61 : 0ull);
    auto& slot = pipelines_[key];
    if (!slot) {
        const std::string shader =
            std::string(settings.classifyTiles ? "ssr_tiled" : "ssr") + (instrumented ? "_instrumented.comp"
                                                                         : hitsOnly   ? "_hits.comp"
                                                                                      : ".comp");
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, shader,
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
                {13, settings.glossy.enabled ? 1u : 0u},
                {14, settings.depthPlaneTest ? 1u : 0u},
                // The miss colour: the environment map when there is one (environment.glsl).
                environmentConstant(environment)});
    }
    return *slot;
}

const gpu::ComputePipeline& SsrPass::compositePipeline(SsrComposite mode,
                                                       const EnvironmentMap* environment) const {
    auto& slot = pipelines_[(1ull << 63) | (environment ? 1ull << 32 : 0) | static_cast<uint64_t>(mode)];
    if (!slot)
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, "ssr_composite.comp",
            std::vector<gpu::SpecializationConstant>{{0, mode == SsrComposite::ArticleAdd ? 1u : 0u},
                                                     environmentConstant(environment)});
    return *slot;
}

const gpu::ComputePipeline& SsrPass::debugViewPipeline(SsrView view) const {
    auto& slot = pipelines_[(1ull << 62) | static_cast<uint64_t>(view)];
    if (!slot)
        slot = std::make_unique<gpu::ComputePipeline>(
            context_, "ssr_debug_view.comp",
            std::vector<gpu::SpecializationConstant>{{0, view == SsrView::HitMask ? 1u : 2u}});
    return *slot;
}

const gpu::ComputePipeline& SsrPass::depthConversionPipeline() const {
    auto& slot = pipelines_[0x200u];
    if (!slot) // the Hi-Z level-0 shader with its reversed-Z constant: stores 1 - depth
        slot = std::make_unique<gpu::ComputePipeline>(context_, "hiz_copy.comp",
                                                      std::vector<gpu::SpecializationConstant>{{0, 1u}});
    return *slot;
}

SsrPass::Outputs SsrPass::addTo(RenderGraph& graph, const Inputs& inputs, const SsrSettings& settings) const {
    if (settings.glossyView())
        throw Error(std::string("SSR pass: the '") + viewName(settings.view) +
                    "' view is the glossy chain's: use SsrChain (common/ssr_chain.h)");
    const Trace traced = trace(graph, inputs, settings);
    const TextureHandle color = composite(graph, inputs, traced, traced.reflection, settings);
    return present(graph, inputs, traced, traced.reflection, color, settings);
}

SsrPass::Trace SsrPass::trace(RenderGraph& graph, const Inputs& inputs, const SsrSettings& settings) const {
    validateSettings(settings);
    checkDepthInput(graph, inputs.depth, "SSR pass");
    const SsrCameraUniforms camera = ssrCameraUniforms(inputs.camera);
    Inputs in = inputs;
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
                ctx.bindPipeline(convert).bind("depthTexture", depth).bind("level0", standard).commit();
                dispatchFor(ctx.cmd(), ctx.extent(standard));
            });
        in.depth = standard;
    }
    const bool hiz = settings.tracer == SsrTracer::HiZ;
    if (hiz && !in.hiz.valid())
        throw Error("SSR pass: the 'hiz' tracer needs Inputs::hiz (add the Hi-Z pass: HiZPass::addTo)");
    if (settings.composite == SsrComposite::Fresnel && !in.specular.valid())
        throw Error("SSR pass: the Fresnel composite needs Inputs::specular (the lighting or forward pass's "
                    "specular output)");
    const bool instrumented = settings.instrumented();
    const bool writesHits = settings.writesHits();
    const gpu::ComputePipeline& trace = tracePipeline(settings, in.environment);

    Outputs out;
    out.reflection = graph.createTexture("ssr-reflection", {kSceneColorFormat});
    if (writesHits)
        out.hits = graph.createTexture("ssr-hits", {VK_FORMAT_R32G32B32A32_SFLOAT});
    BufferHandle statistics;
    if (instrumented) {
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
        if (writesHits)
            target.hits = graph.createTexture("ssr-hits-half", {VK_FORMAT_R32G32B32A32_SFLOAT, size});
    }
    std::optional<SsrTileList> tileList;
    if (settings.classifyTiles) {
        const SsrTileClassifier::Outputs classified =
            tiles_.addTo(graph, {.normalMask = in.normalMask,
                                 .reflection = target.reflection,
                                 .hits = target.hits,
                                 .size = traceSize,
                                 .halfResolution = half,
                                 .tileWidth = settings.workgroupWidth,
                                 .tileHeight = settings.workgroupHeight,
                                 .maxRoughness = settings.maxRoughness});
        tileList = classified.tiles;
        target.reflection = classified.reflection;
        target.hits = classified.hits;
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
            if (writesHits)
                target.hits = tileList ? b.readWriteStorage(target.hits) : b.writeStorage(target.hits);
            if (instrumented)
                statistics = b.write(statistics, Access::StorageReadWrite);
            if (tileList) {
                b.read(tileList->arguments, Access::IndirectRead);
                b.read(tileList->tiles, Access::StorageRead);
            }
        },
        [&trace, in, target, statistics, params, camera, instrumented, writesHits, hiz, tileList,
         groupW = settings.workgroupWidth, groupH = settings.workgroupHeight](PassContext& ctx) {
            PassBindings bindings = ctx.bindPipeline(trace);
            // Without a map the trace never reads these bindings; scene colour stands in.
            bindEnvironment(bindings, in.environment, ctx.view(in.sceneColor),
                            ctx.gpu().sampler(gpu::SamplerKind::NearestClamp));
            bindings.bind("FrameUniforms", ctx.uploadUniform(camera))
                .bind("sceneColorTexture", in.sceneColor)
                .bind("depthTexture", in.depth)
                .bind("normalMaskTexture", in.normalMask)
                .bind("reflectionImage", target.reflection)
                // Linear tracers never read the pyramid; the depth buffer stands in for it.
                .bind("hizTexture", hiz ? in.hiz : in.depth);
            if (writesHits)
                bindings.bind("hitImage", target.hits);
            if (instrumented)
                bindings.bind("SsrStatistics", statistics);
            if (tileList)
                bindings.bind("SsrTileList", tileList->tiles);
            bindings.pushConstants(params).commit();
            if (tileList)
                vkCmdDispatchIndirect(ctx.cmd(), ctx.buffer(tileList->arguments), 0);
            else
                dispatchFor(ctx.cmd(), ctx.extent(target.reflection), groupW, groupH);
        });
    if (half) {
        const SsrUpsampler::Outputs upsampled =
            upsampler_.addTo(graph, {.depth = in.depth,
                                     .normalMask = in.normalMask,
                                     .halfReflection = target.reflection,
                                     .halfHits = target.hits,
                                     .reflection = out.reflection,
                                     .hits = out.hits,
                                     .maxRoughness = settings.maxRoughness,
                                     .camera = camera});
        out.reflection = upsampled.reflection;
        out.hits = upsampled.hits;
    } else {
        out.reflection = target.reflection;
        out.hits = target.hits;
    }

    return {out.reflection, out.hits, statistics, in.depth, camera, out.tiles};
}

TextureHandle SsrPass::composite(RenderGraph& graph, const Inputs& inputs, const Trace& traced,
                                 TextureHandle reflection, const SsrSettings& settings) const {
    const bool fresnel = settings.composite == SsrComposite::Fresnel;
    Inputs in = inputs;
    in.depth = traced.depth;
    const SsrCameraUniforms camera = traced.camera;
    Outputs out;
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
            PassBindings bindings = ctx.bindPipeline(composite);
            // Without a map the composite never reads these bindings; scene colour stands in.
            bindEnvironment(bindings, in.environment, ctx.view(in.sceneColor),
                            ctx.gpu().sampler(gpu::SamplerKind::NearestClamp));
            bindings.bind("FrameUniforms", ctx.uploadUniform(camera))
                .bind("sceneColorTexture", in.sceneColor)
                .bind("depthTexture", in.depth)
                .bind("normalMaskTexture", in.normalMask)
                // The article's composite never reads the specular weight; scene colour stands in.
                .bind("specularTexture", fresnel ? in.specular : in.sceneColor)
                .bind("reflectionImage", out.reflection)
                .bind("outputImage", out.color)
                .commit();
            dispatchFor(ctx.cmd(), ctx.extent(out.color));
        });
    return out.color;
}

SsrPass::Outputs SsrPass::present(RenderGraph& graph, const Inputs& inputs, const Trace& traced,
                                  TextureHandle reflection, TextureHandle color,
                                  const SsrSettings& settings) const {
    const Inputs& in = inputs;
    const bool instrumented = settings.instrumented();
    BufferHandle statistics = traced.statistics;
    Outputs out{color, reflection, traced.hits};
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
                ctx.bindPipeline(view)
                    .bind("sceneColorTexture", in.sceneColor)
                    .bind("hitImage", out.hits)
                    .bind("outputImage", shown)
                    .bind("SsrStatistics", statistics)
                    .commit();
                dispatchFor(ctx.cmd(), ctx.extent(shown));
            });
        out.color = shown;
    }
    return out;
}

SsrPass::Inputs SsrPass::inputsFrom(const Blackboard& bb, const SsrSettings& settings) {
    constexpr const char* kName = "ssr";
    const TextureHandle* specular = bb.find(kSpecular);
    const TextureHandle* pyramid = bb.find(kHiZ);
    const BufferHandle* readback = bb.find(kSsrStatisticsReadback);
    return {.sceneColor = bb.get(kSceneColor, kName),
            .depth = bb.get(kDepth, kName),
            .normalMask = bb.get(kNormalMask, kName),
            .camera = bb.get(kSsrCamera, kName),
            // Required only by some settings: asked for by name then, so a missing one is
            // reported as the blackboard entry it is.
            .specular = settings.composite == SsrComposite::Fresnel ? bb.get(kSpecular, kName)
                        : specular                                  ? *specular
                                                                    : TextureHandle{},
            .hiz = settings.tracer == SsrTracer::HiZ ? bb.get(kHiZ, kName)
                   : pyramid                         ? *pyramid
                                                     : TextureHandle{},
            .statisticsReadback = readback ? *readback : BufferHandle{},
            .environment = environmentOf(bb)};
}

void SsrPass::publish(Blackboard& bb, const Outputs& out) {
    constexpr const char* kName = "ssr";
    bb.put(kColor, out.color, kName);
    bb.put(kSsrReflection, out.reflection, kName);
    if (out.hits.valid())
        bb.put(kSsrHits, out.hits, kName);
}

SsrPass::Outputs SsrPass::addTo(RenderGraph& graph, Blackboard& bb, const SsrSettings& settings) const {
    const Outputs out = addTo(graph, inputsFrom(bb, settings), settings);
    publish(bb, out);
    return out;
}

} // namespace glint::passes
