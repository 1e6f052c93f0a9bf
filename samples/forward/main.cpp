// glint-forward: forward shading -> normal/mask pre-pass -> SSR -> composite, to a PNG.
#include "common/scene_frame.h"
#include "common/ssr_chain.h"
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
#include "hiz/hiz_pass.h"
#include "normal_mask/normal_mask_pass.h"
#include "sample_app.h"

using namespace glint;

int main(int argc, char** argv) {
    samples::SampleOptions options;
    options.out = "glint-forward.png";
    if (auto exitCode = samples::parseOptions(argc, argv, "glint-forward", options))
        return *exitCode;
    return samples::guardedMain("glint-forward", [&] {
        samples::SampleApp app(options);
        const passes::ForwardPass forward(app.context());
        const passes::NormalMaskPass normalMask(app.context());
        const passes::HiZPass hiz(app.context());
        passes::SsrChain ssr(app.context()); // SSR, with the glossy chain when asked for
        const passes::CompositePass composite(app.context());
        app.run([&](graph::RenderGraph& graph, const samples::FrameInputs& frame) {
            // SSR's camera in the pass library's own terms, from the frame's uniforms.
            const passes::SsrCamera camera = samples::ssrCameraOf(frame);
            const passes::SceneInputs sceneInputs{app.scene(), frame.frameUniforms};
            const auto f = forward.addTo(graph, sceneInputs, app.environment());
            auto shown = f.color;
            if (options.ssr) { // forward pays for SSR with the normal/mask pre-pass
                const auto normals = normalMask.addTo(graph, sceneInputs, f.depth);
                const auto pyramid = options.ssr->tracer == passes::SsrTracer::HiZ ? hiz.addTo(graph, f.depth)
                                                                                   : graph::TextureHandle{};
                shown = ssr.addTo(graph,
                                  {f.color, f.depth, normals, camera, frame.ssrStatistics, pyramid,
                                   f.specular, app.environment()},
                                  *options.ssr)
                            .ssr.color;
            }
            composite.addTo(graph, shown, frame.output);
            if (frame.comparison.valid())
                composite.addTo(graph, f.color, frame.comparison, {}, "composite-no-ssr");
        });
        return app.exitCode("glint-forward");
    });
}
