#pragma once
// Renders a scene through the same pass compositions as the samples, for image tests,
// and can capture intermediate targets (copied out through the graph by transfer passes).
#include "common/scene_frame.h"
#include "gpu/context.h"
#include "gpu/readback.h"
#include "graph/executor.h"
#include "io/png.h"
#include "scene/frame_uniforms.h"
#include "scene/scene.h"
#include "ssr/ssr_pass.h"

#include <optional>

namespace glint::testing {

using Pipeline = passes::PipelineKind;

struct RenderOptions {
    Pipeline pipeline = Pipeline::Deferred;
    uint32_t width = 320;
    uint32_t height = 180;
    std::optional<passes::SsrSettings> ssr; // nullopt: SSR off
    bool capture = false;                   // read back depth, normal+mask, scene color, SSR color and hits
    passes::HiZBuild hizBuild = passes::HiZBuild::SingleDispatch;
    std::optional<passes::VignetteSettings> vignette;    // docs/PASSES.md's example pass
    const passes::EnvironmentMap* environment = nullptr; // nullptr: the procedural sky
};

struct RenderResult {
    io::Rgba8Image image;
    std::vector<graph::PassTiming> timings;
    scene::FrameUniforms uniforms{};
    // With RenderOptions::capture:
    gpu::HostImage depth, normalMask, sceneColor, ssrColor, hits;
    gpu::HostImage ssrReflection, specular; // reflection colour + confidence; specular weight + roughness
    std::vector<gpu::HostImage> hizLevels;  // with the hiz tracer
    passes::SsrStatistics statistics;
    // With capture and SsrSettings::classifyTiles: the tiles the classification listed
    // (x | y << 16, in the order written) and the dispatch arguments' x.
    std::vector<uint32_t> tiles;
    uint32_t tileArgumentsX = 0;
};

RenderResult renderScene(gpu::Context& context, const scene::Scene& scene, const RenderOptions& options);

} // namespace glint::testing
