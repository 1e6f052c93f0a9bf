#pragma once
// Screen-space reflections: a tracing compute pass that writes the reflection colour and
// its confidence, and a composite pass that puts it into the scene colour in place of
// the environment's specular term (plus small helper passes for the debug views and
// statistics). Adding SSR to a pipeline is one call, ssr.addTo(graph, blackboard,
// settings), after any passes that published scene colour, depth, normal + roughness (and
// the camera); the pass never knows which pipeline produced them.
#include "gpu/pipeline.h"
#include "graph/blackboard.h"
#include "graph/render_graph.h"
#include "ssr/ssr_camera.h"
#include "ssr/ssr_settings.h"
#include "ssr/ssr_tiles.h"
#include "ssr/ssr_upsample.h"

#include <map>
#include <memory>

namespace glint::passes {

class EnvironmentMap;

// Status values in SsrPass::Outputs::hits.z.
enum class SsrStatus : int { NotReflective = 0, NotTraced = 1, Miss = 2, Hit = 3 };

// Mirrors the shader's statistics buffer.
struct SsrStatistics {
    uint32_t maxSamples = 0;
    uint32_t tracedPixels = 0;
    uint32_t hitPixels = 0;
    uint32_t totalSamplesLow = 0;
    uint32_t totalSamplesHigh = 0;
    uint64_t totalSamples() const { return (uint64_t(totalSamplesHigh) << 32) | totalSamplesLow; }
};

// The camera SSR traces with, published by whoever builds the frame (SceneFrame: from
// the frame uniforms), and an optional host-visible buffer of sizeof(SsrStatistics) that
// receives the statistics of instrumented runs.
inline constexpr graph::BlackboardKey<SsrCamera> kSsrCamera{"ssrCamera"};
inline constexpr graph::BlackboardKey<graph::BufferHandle> kSsrStatisticsReadback{"ssrStatisticsReadback"};
// What SSR publishes besides kColor (the composited scene, or the debug view asked for).
inline constexpr graph::BlackboardKey<graph::TextureHandle> kSsrReflection{"ssrReflection"};
inline constexpr graph::BlackboardKey<graph::TextureHandle> kSsrHits{"ssrHits"};

class SsrPass {
public:
    struct Inputs {
        graph::TextureHandle sceneColor; // linear HDR (kSceneColorFormat)
        graph::TextureHandle depth;      // D32, D24S8 or D16 (depth-only view), convention in camera.depth
        graph::TextureHandle normalMask; // world normal xyz, smoothness w (0: not traced)
        SsrCamera camera;                // the matrices that rasterized `depth`, and the viewport
        // Shading's environment specular weight (rgb) and roughness (a); needed by the
        // Fresnel composite (LightingPass / ForwardPass outputs).
        graph::TextureHandle specular;
        graph::TextureHandle hiz; // the Hi-Z pass's pyramid; needed by (only) the hiz tracer
        // Optional: a host-visible buffer of sizeof(SsrStatistics) that receives this frame's
        // statistics (instrumented runs only).
        graph::BufferHandle statisticsReadback;
        // The environment lighting/forward shaded with (the term the composite replaces);
        // nullptr: the procedural sky. Must outlive the graph's execution.
        const EnvironmentMap* environment = nullptr;
    };
    struct Outputs {
        graph::TextureHandle color;      // what settings.view asks for (the composited scene by default)
        graph::TextureHandle reflection; // RGBA16F: reflection colour (environment on a miss), confidence
        graph::TextureHandle hits;       // RGBA32F: hit uv, status, samples (SsrSettings::writesHits only)
        SsrTileList tiles;               // with classifyTiles: the traced tiles and their dispatch arguments
    };
    // What the tracing pass made: the inputs of the composite, the temporal and denoise passes.
    struct Trace {
        graph::TextureHandle reflection; // RGBA16F: reflection colour (environment on a miss), confidence
        graph::TextureHandle hits;       // SsrSettings::writesHits only
        graph::BufferHandle statistics;  // instrumented only
        graph::TextureHandle depth;      // the depth the tracer compared (standard convention)
        SsrCameraUniforms camera;        // the standard-convention camera it traced with
        SsrTileList tiles;               // with classifyTiles: the traced tiles and their dispatch arguments
    };

    explicit SsrPass(gpu::Context& context);
    ~SsrPass();

    // Throws glint::Error naming the pass if the settings are invalid. trace + composite +
    // present; the glossy chain's views need SsrChain (common/ssr_chain.h).
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const SsrSettings& settings) const;
    // Inputs kSceneColor, kDepth, kNormalMask, kSsrCamera; kSpecular for the Fresnel
    // composite, kHiZ for the hiz tracer, kSsrStatisticsReadback if published. Publishes
    // kColor, kSsrReflection and (instrumented) kSsrHits.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard,
                  const SsrSettings& settings) const;
    // The blackboard form's two halves, for SsrChain's blackboard form.
    static Inputs inputsFrom(const graph::Blackboard& blackboard, const SsrSettings& settings);
    static void publish(graph::Blackboard& blackboard, const Outputs& outputs);

    // The steps of addTo, for SsrChain, which puts temporal accumulation and the denoise
    // between tracing and compositing.
    Trace trace(graph::RenderGraph& graph, const Inputs& inputs, const SsrSettings& settings) const;
    // The scene colour with `reflection` (colour, confidence) composited in.
    graph::TextureHandle composite(graph::RenderGraph& graph, const Inputs& inputs, const Trace& trace,
                                   graph::TextureHandle reflection, const SsrSettings& settings) const;
    // The statistics readback and the view settings.view asks for (Final, Reflection, HitMask, Steps).
    Outputs present(graph::RenderGraph& graph, const Inputs& inputs, const Trace& trace,
                    graph::TextureHandle reflection, graph::TextureHandle color,
                    const SsrSettings& settings) const;

private:
    const gpu::ComputePipeline& tracePipeline(const SsrSettings& settings,
                                              const EnvironmentMap* environment) const;
    const gpu::ComputePipeline& compositePipeline(SsrComposite mode, const EnvironmentMap* environment) const;
    const gpu::ComputePipeline& debugViewPipeline(SsrView view) const;
    const gpu::ComputePipeline& depthConversionPipeline() const;

    gpu::Context& context_;
    // Pipelines are made on first use per settings combination; addTo stays const for its
    // callers (one thread builds a graph at a time).
    mutable std::map<uint64_t, std::unique_ptr<gpu::ComputePipeline>> pipelines_;
    SsrTileClassifier tiles_;
    SsrUpsampler upsampler_;
};

} // namespace glint::passes
