#pragma once
// SSR with its glossy chain: the tracing pass, then (SsrSettings::glossy on) temporal
// accumulation and the spatial denoise, then the composite and the view asked for. With
// glossy off it is exactly SsrPass::addTo. One SsrChain per view: it remembers nothing
// between frames itself (the history lives in the graph's history textures), but a
// renderer keeps one for its pipelines.
#include "graph/blackboard.h"
#include "ssr/ssr_pass.h"
#include "ssr_denoise/ssr_denoise_pass.h"
#include "ssr_temporal/ssr_temporal_pass.h"

namespace glint::passes {

class SsrChain {
public:
    using Inputs = SsrPass::Inputs;
    struct Outputs {
        SsrPass::Outputs ssr;     // color: what settings.view asks for; reflection: what was composited
        graph::TextureHandle raw; // glossy: this frame's stochastic reflection
        graph::TextureHandle accumulated; // glossy: premultiplied temporal average
        graph::TextureHandle historyInfo; // glossy: frames accumulated (x), moments, view distance
        bool historyReset = false;        // glossy: this frame ignored the history (first frame or a cut)
    };

    explicit SsrChain(gpu::Context& context);
    Outputs addTo(graph::RenderGraph& graph, const Inputs& inputs, const SsrSettings& settings) const;
    // The inputs SsrPass's blackboard form reads; publishes what it publishes.
    Outputs addTo(graph::RenderGraph& graph, graph::Blackboard& blackboard,
                  const SsrSettings& settings) const;

private:
    SsrPass ssr_;
    SsrTemporalPass temporal_;
    SsrDenoisePass denoise_;
};

} // namespace glint::passes
