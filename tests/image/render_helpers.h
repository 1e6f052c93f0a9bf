#pragma once
// Renders a scene through the same pass compositions as the samples, for image tests.
#include "gpu/context.h"
#include "io/png.h"
#include "scene/scene.h"

#include <functional>

namespace glint::testing {

enum class Pipeline { Deferred, Forward };

struct RenderResult {
    io::Rgba8Image image;
    std::size_t passCount = 0;
};

RenderResult renderScene(gpu::Context& context, const scene::Scene& scene, Pipeline pipeline, uint32_t width,
                         uint32_t height);

} // namespace glint::testing
