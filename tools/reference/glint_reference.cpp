// glint-reference: the ray-traced reference for SSR (Embree, CPU, std::thread). For a
// scene and camera as glint-deferred takes them, it writes the true specular reflection
// term (mirror: one ray; ggx: Monte Carlo over the GGX lobe) and the image shaded with
// it, as PNG and PFM, plus what a screen-space tracer can know per pixel (truth image).
// With --environment it lights and reflects an HDR map baked as glint's passes bake it.
#include "camera_option.h"
#include "command_line.h"
#include "number_parse.h"
#include "reference_output.h"
#include "reflection_reference.h"
#include "scene/builtin_scenes.h"
#include "scene/frame_uniforms.h"
#include "scene/gltf_loader.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <optional>

using namespace glint;

namespace {

constexpr uint32_t kMaxSide = 8192;
constexpr uint32_t kMaxSamples = 65536;

struct Options {
    std::string scene = "temple", out = "glint-reference", environment;
    uint32_t width = 1280, height = 720;
    std::optional<samples::CameraPlacement> camera;
    reference::ReferenceSettings settings;
    std::optional<float> roughness;
    scene::GltfOptions gltf;
};

struct Raw {
    std::string size = "1280x720", camera, model = "mirror", samples = "256", threads = "0", roughness;
    std::string metallicRule = "0.5", roughnessRule = "0.35";
};

void convert(const Raw& raw, Options& o) {
    const cli::Size2 size = cli::parseSize("--size", raw.size, 1, kMaxSide);
    o.width = size.width;
    o.height = size.height;
    if (raw.model == "mirror")
        o.settings.model = reference::ReflectionModel::Mirror;
    else if (raw.model == "ggx")
        o.settings.model = reference::ReflectionModel::Ggx;
    else
        throw cli::UsageError("--model", "unknown model '" + raw.model + "' (mirror, ggx)");
    o.settings.samples = uint32_t(cli::parseUnsigned("--samples", raw.samples, 1, kMaxSamples));
    o.settings.threads = uint32_t(cli::parseUnsigned("--threads", raw.threads, 0, 1024));
    if (!raw.roughness.empty())
        o.roughness = float(cli::parseReal("--roughness", raw.roughness, {0.0, 1.0}));
    o.gltf.reflectiveMetallic = float(cli::parseReal("--reflective-metallic", raw.metallicRule, {0.0, 1.0}));
    o.gltf.reflectiveRoughness =
        float(cli::parseReal("--reflective-roughness", raw.roughnessRule, {0.0, 1.0}));
    if (!raw.camera.empty()) {
        o.camera = samples::parseCameraPlacement(raw.camera);
        if (!o.camera)
            throw cli::UsageError("--camera",
                                  "must be x,y,z:tx,ty,tz (six finite numbers, position != target), got '" +
                                      raw.camera + "'");
    }
    if (o.scene != "temple")
        cli::requireInputFile("--scene", o.scene);
    if (!o.environment.empty())
        cli::requireInputFile("--environment", o.environment);
    for (const char* suffix :
         {"-reflection.png", "-reflection.pfm", "-shaded.png", "-shaded.pfm", "-truth.png"})
        cli::requireWritableOutput("--out", o.out + suffix);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"glint-reference: ray-traced (Embree) reference of the specular reflection term"};
    app.footer(cli::exitCodesHelp());
    Options o;
    Raw raw;
    app.add_option("--scene", o.scene, "'temple' (built in) or a .gltf/.glb file")->capture_default_str();
    app.add_option("--size", raw.size, "image size WxH, 1.." + std::to_string(kMaxSide) + " each")
        ->capture_default_str();
    app.add_option("--camera", raw.camera,
                   "camera position and target: x,y,z:tx,ty,tz (default: the scene's)");
    app.add_option("--model", raw.model, "mirror (one ray) | ggx (Monte Carlo over the GGX lobe)")
        ->capture_default_str();
    app.add_option("--samples", raw.samples, "GGX samples per pixel, 1.." + std::to_string(kMaxSamples))
        ->capture_default_str();
    app.add_option("--threads", raw.threads, "worker threads (0: one per hardware thread)")
        ->capture_default_str();
    app.add_option("--roughness", raw.roughness,
                   "give every reflective material this roughness (0..1, no per-tile variation)");
    app.add_option("--reflective-metallic", raw.metallicRule,
                   "glTF: materials at least this metallic (0..1) are reflective (mask 1)")
        ->capture_default_str();
    app.add_option("--reflective-roughness", raw.roughnessRule,
                   "glTF: materials at most this rough (0..1) are reflective (mask 1)")
        ->capture_default_str();
    app.add_option("--environment", o.environment,
                   "a Radiance .hdr equirect environment map, as glint's samples take it (default: the "
                   "procedural sky)");
    app.add_option("--out", o.out,
                   "output base: BASE-reflection.{png,pfm}, BASE-shaded.{png,pfm}, BASE-truth.png")
        ->capture_default_str();
    if (auto exitCode = cli::parseCommandLine(app, "glint-reference", argc, argv, [&] { convert(raw, o); }))
        return *exitCode;
    try {
        scene::Scene s = o.scene == "temple" ? scene::makeTempleScene() : scene::loadGltf(o.scene, o.gltf);
        if (o.camera)
            samples::placeCamera(s, *o.camera);
        if (o.roughness)
            s = reference::withReflectiveRoughness(s, *o.roughness);
        const auto start = std::chrono::steady_clock::now();
        std::optional<reference::EnvironmentLighting> environment;
        if (!o.environment.empty()) {
            environment.emplace(reference::EnvironmentLighting::load(o.environment, o.settings.threads));
            o.settings.environment = &*environment;
            std::printf("environment: %s (%ux%u)\n", o.environment.c_str(),
                        environment->radianceMips()[0].width, environment->radianceMips()[0].height);
        }
        const reference::RayScene rays(s);
        const reference::ReferenceFrame frame =
            reference::renderReference(rays, scene::makeFrameUniforms(s, o.width, o.height), o.settings);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::size_t counts[5] = {};
        for (reference::ReflectionTruth t : frame.truth)
            ++counts[std::size_t(t)];
        std::printf("glint-reference: %ux%u, %s%s, %.2f s\n", o.width, o.height,
                    o.settings.model == reference::ReflectionModel::Mirror ? "mirror" : "ggx",
                    o.settings.model == reference::ReflectionModel::Ggx
                        ? (", " + std::to_string(o.settings.samples) + " samples/pixel").c_str()
                        : "",
                    seconds);
        std::printf("truth: visible %zu, sky %zu, off-screen %zu, occluded %zu, background %zu\n",
                    counts[std::size_t(reference::ReflectionTruth::Visible)],
                    counts[std::size_t(reference::ReflectionTruth::Sky)],
                    counts[std::size_t(reference::ReflectionTruth::OffScreen)],
                    counts[std::size_t(reference::ReflectionTruth::Occluded)],
                    counts[std::size_t(reference::ReflectionTruth::Background)]);
        for (const std::string& path : reference::writeReferenceFiles(o.out, frame))
            std::printf("wrote %s\n", path.c_str());
        return cli::kExitOk;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "glint-reference: error: %s\n", e.what());
        return cli::kExitFailure;
    }
}
