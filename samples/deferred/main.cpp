// glint-deferred: G-buffer -> deferred lighting -> SSR -> composite, rendered to a PNG.
#include "common/scene_frame.h"
#include "common/ssr_chain.h"
#include "composite/composite_pass.h"
#include "gbuffer/gbuffer_pass.h"
#include "hiz/hiz_pass.h"
#include "lighting/lighting_pass.h"
#include "sample_app.h"

using namespace glint;

int main(int argc, char** argv) {
    samples::SampleOptions options;
    options.out = "glint-deferred.png";
    if (auto exitCode = samples::parseOptions(argc, argv, "glint-deferred", options))
        return *exitCode;
    return samples::guardedMain("glint-deferred", [&] {
        samples::SampleApp app(options);
        const passes::GBufferPass gbuffer(app.context());
        const passes::LightingPass lighting(app.context());
        const passes::HiZPass hiz(app.context());
        passes::SsrChain ssr(app.context()); // SSR, with the glossy chain when asked for
        const passes::CompositePass composite(app.context());
        app.run([&](graph::RenderGraph& graph, const samples::FrameInputs& frame) {
            // SSR's camera in the pass library's own terms, from the frame's uniforms.
            const passes::SsrCamera camera = samples::ssrCameraOf(frame);
            const auto g = gbuffer.addTo(graph, {app.scene(), frame.frameUniforms});
            const auto lit = lighting.addTo(
                graph, {g.albedo, g.material, g.normalMask, g.depth, frame.frameUniforms, app.environment()});
            auto shown = lit.color;
            if (options.ssr) { // SSR is one call (two with the Hi-Z tracer's pyramid)
                const auto pyramid = options.ssr->tracer == passes::SsrTracer::HiZ ? hiz.addTo(graph, g.depth)
                                                                                   : graph::TextureHandle{};
                shown = ssr.addTo(graph,
                                  {lit.color, g.depth, g.normalMask, camera, frame.ssrStatistics, pyramid,
                                   lit.specular, app.environment()},
                                  *options.ssr)
                            .ssr.color;
            }
            composite.addTo(graph, shown, frame.output);
            if (frame.comparison.valid())
                composite.addTo(graph, lit.color, frame.comparison, {}, "composite-no-ssr");
        });
        return app.exitCode("glint-deferred");
    });
}
