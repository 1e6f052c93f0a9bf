// glint-deferred: G-buffer -> deferred lighting -> SSR -> composite, rendered to a PNG.
// The pipeline is passes::SceneFrame's (passes/common/scene_frame.cpp), the one
// composition every program renders through.
#include "common/scene_frame.h"
#include "sample_app.h"

using namespace glint;

int main(int argc, char** argv) {
    samples::SampleOptions options;
    options.out = "glint-deferred.png";
    if (auto exitCode = samples::parseOptions(argc, argv, "glint-deferred", options))
        return *exitCode;
    return samples::guardedMain("glint-deferred", [&] {
        samples::SampleApp app(options);
        app.run(passes::PipelineKind::Deferred);
        return app.exitCode("glint-deferred");
    });
}
