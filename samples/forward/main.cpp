// glint-forward: forward shading -> normal/mask pre-pass -> SSR -> composite, to a PNG.
// The pipeline is passes::SceneFrame's (passes/common/scene_frame.cpp), the one
// composition every program renders through.
#include "common/scene_frame.h"
#include "sample_app.h"

using namespace glint;

int main(int argc, char** argv) {
    samples::SampleOptions options;
    options.out = "glint-forward.png";
    if (auto exitCode = samples::parseOptions(argc, argv, "glint-forward", options))
        return *exitCode;
    return samples::guardedMain("glint-forward", [&] {
        samples::SampleApp app(options);
        app.run(passes::PipelineKind::Forward);
        return app.exitCode("glint-forward");
    });
}
