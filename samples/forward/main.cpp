// glint-forward: forward shading -> composite, rendered to a PNG.
#include "composite/composite_pass.h"
#include "forward/forward_pass.h"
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
        const passes::CompositePass composite(app.context());

        app.run([&](graph::RenderGraph& graph, const samples::FrameInputs& frame) {
            const auto f = forward.addTo(graph, {app.scene(), frame.frameUniforms});
            composite.addTo(graph, f.color, frame.output);
        });
    });
}
