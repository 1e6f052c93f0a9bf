// glint-deferred: G-buffer -> deferred lighting -> composite, rendered to a PNG.
#include "composite/composite_pass.h"
#include "gbuffer/gbuffer_pass.h"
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
        const passes::CompositePass composite(app.context());

        app.run([&](graph::RenderGraph& graph, const samples::FrameInputs& frame) {
            const auto g = gbuffer.addTo(graph, {app.scene(), frame.frameUniforms});
            const auto color =
                lighting.addTo(graph, {g.albedo, g.material, g.normalMask, g.depth, frame.frameUniforms});
            composite.addTo(graph, color, frame.output);
        });
    });
}
