#pragma once
// An HDR environment map on the device: the equirect radiance of a Radiance .hdr file
// (float16, with its mip chain), its GGX pre-filtered specular version (one mip per
// roughness, split-sum) and its diffuse irradiance. Made once at load: the file is
// uploaded and pre-filtered by compute passes in a render graph of its own, run and waited
// for; after that it is immutable, so the passes that shade with it (lighting, forward,
// the SSR composite) bind it without declaring it to their frame's graph, as they do the
// scene's textures. Without a map those passes shade with the procedural sky of
// shaders/include/environment.glsl.
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "graph/pass_bindings.h"
#include "io/hdr_image.h"

#include <memory>
#include <string>

namespace glint::gpu {
class Context;
}

namespace glint::passes {

constexpr VkFormat kEnvironmentFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr uint32_t kEnvironmentSpecularLevels = 6; // roughness 0, 0.2, ..., 1
constexpr uint32_t kEnvironmentSpecularMaxWidth = 1024;
constexpr uint32_t kEnvironmentSpecularMinWidth = 64; // keeps kEnvironmentSpecularLevels mips
constexpr uint32_t kEnvironmentIrradianceWidth = 32;  // irradiance is smooth: 32x16 is plenty
constexpr uint32_t kEnvironmentSpecularSamples = 128;
constexpr uint32_t kEnvironmentIrradianceSamples = 256;

class EnvironmentMap {
public:
    // Uploads `image` and bakes the pre-filtered maps; `name` (the file) labels errors and
    // debug names. Throws glint::Error naming it if the device cannot hold the image.
    EnvironmentMap(gpu::Context& context, const io::HdrImage& image, const std::string& name);
    ~EnvironmentMap();
    EnvironmentMap(const EnvironmentMap&) = delete;
    EnvironmentMap& operator=(const EnvironmentMap&) = delete;

    // Reads a .hdr file (io::readHdr: errors name the file) and makes its map.
    static std::unique_ptr<EnvironmentMap> load(gpu::Context& context, const std::string& path);

    const std::string& name() const { return name_; }
    // All three are in VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL, sampled through sampler().
    const gpu::Image& radiance() const { return *radiance_; }
    const gpu::Image& specular() const { return *specular_; } // mip m: GGX at roughness m / (levels - 1)
    const gpu::Image& irradiance() const { return *irradiance_; }
    // Linear with linear mips, repeating around the horizon (u), clamped at the poles (v).
    VkSampler sampler() const { return sampler_; }

private:
    void bake(gpu::Context& context, const io::HdrImage& image);
    std::string name_;
    VkDevice device_;
    std::unique_ptr<gpu::Image> radiance_;
    std::unique_ptr<gpu::Image> specular_;
    std::unique_ptr<gpu::Image> irradiance_;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

// What a pass that shades with the environment adds to its pipeline and bindings (its
// shaders define GLINT_ENVIRONMENT_BINDING, see environment.glsl; the layout comes from
// their reflection).
// Specialization constant 64 (kEnvironmentMap): on when `map` is given.
gpu::SpecializationConstant environmentConstant(const EnvironmentMap* map);
// Binds environment.glsl's three maps by name. Without a map the shader never reads them
// (kEnvironmentMap is off), but every binding of the pipeline needs a valid descriptor:
// `standIn`, any sampled view the pass already reads in READ_ONLY_OPTIMAL, fills them.
void bindEnvironment(graph::PassBindings& bindings, const EnvironmentMap* map, VkImageView standIn,
                     VkSampler standInSampler);

} // namespace glint::passes
