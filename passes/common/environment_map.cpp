#include "common/environment_map.h"

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/vk_check.h"
#include "graph/executor.h"
#include "graph/pass_context.h"

#include <algorithm>
#include <bit>
#include <glm/gtc/packing.hpp>

namespace glint::passes {

using namespace graph;

namespace {

constexpr uint32_t kEnvironmentConstantId = 64; // environment.glsl's kEnvironmentMap
constexpr float kHalfMax = 65504.0f;

uint32_t mipCount(uint32_t width, uint32_t height) {
    return std::bit_width(std::max(width, height));
}

// A texture the bake fills and leaves for the scene passes to sample.
ImportedState bakedForSampling() {
    ImportedState s;
    s.hasContent = false;
    s.finalLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    s.finalAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    return s;
}

void dispatchFor(VkCommandBuffer cmd, Extent e) {
    vkCmdDispatch(cmd, (e.width + 7) / 8, (e.height + 7) / 8, 1);
}

struct PrefilterParams {
    float roughness;
    uint32_t sampleCount;
};

std::vector<uint16_t> halfTexels(const io::HdrImage& image) {
    std::vector<uint16_t> texels(std::size_t(image.width) * image.height * 4);
    for (std::size_t i = 0, n = std::size_t(image.width) * image.height; i < n; ++i) {
        for (int c = 0; c < 3; ++c) // float16 holds at most 65504; brighter texels saturate there
            texels[i * 4 + c] = glm::packHalf1x16(std::clamp(image.rgb[i * 3 + c], 0.0f, kHalfMax));
        texels[i * 4 + 3] = glm::packHalf1x16(1.0f);
    }
    return texels;
}

} // namespace

EnvironmentMap::EnvironmentMap(gpu::Context& context, const io::HdrImage& image, const std::string& name)
    : name_(name), device_(context.device()) {
    const uint32_t limit = context.properties().limits.maxImageDimension2D;
    if (image.width == 0 || image.height == 0 || image.width > limit || image.height > limit)
        throw Error("environment '" + name + "': " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " is outside this device's maxImageDimension2D (" +
                    std::to_string(limit) + ")");
    if (image.rgb.size() != std::size_t(image.width) * image.height * 3)
        throw Error("environment '" + name + "': " + std::to_string(image.rgb.size()) + " values for " +
                    std::to_string(image.width) + "x" + std::to_string(image.height) + " pixels");
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    radiance_ = std::make_unique<gpu::Image>(
        context,
        gpu::ImageDesc{"environment-radiance", kEnvironmentFormat, image.width, image.height,
                       mipCount(image.width, image.height), 1, usage | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    // The specular map keeps the source's resolution up to a cap (roughness 0 is its mip 0),
    // and at least enough for all roughness levels; 2:1 like an equirect.
    const uint32_t width =
        std::clamp(image.width, kEnvironmentSpecularMinWidth, kEnvironmentSpecularMaxWidth);
    specular_ = std::make_unique<gpu::Image>(context,
                                             gpu::ImageDesc{"environment-specular", kEnvironmentFormat, width,
                                                            width / 2, kEnvironmentSpecularLevels, 1, usage});
    irradiance_ = std::make_unique<gpu::Image>(
        context, gpu::ImageDesc{"environment-irradiance", kEnvironmentFormat, kEnvironmentIrradianceWidth,
                                kEnvironmentIrradianceWidth / 2, 1, 1, usage});

    VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    s.magFilter = VK_FILTER_LINEAR;
    s.minFilter = VK_FILTER_LINEAR;
    s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    s.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    s.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    s.maxLod = VK_LOD_CLAMP_NONE;
    gpu::check(vkCreateSampler(device_, &s, nullptr, &sampler_),
               "vkCreateSampler (environment '" + name + "')");
    try {
        bake(context, image);
    } catch (...) {
        vkDestroySampler(device_, sampler_, nullptr);
        throw;
    }
}

EnvironmentMap::~EnvironmentMap() {
    vkDestroySampler(device_, sampler_, nullptr);
}

std::unique_ptr<EnvironmentMap> EnvironmentMap::load(gpu::Context& context, const std::string& path) {
    return std::make_unique<EnvironmentMap>(context, io::readHdr(path), path);
}

// Upload, the radiance mip chain, every specular mip and the irradiance map: one graph,
// so the graph places every barrier and layout transition; run once and waited for.
void EnvironmentMap::bake(gpu::Context& context, const io::HdrImage& image) {
    const std::vector<uint16_t> texels = halfTexels(image);
    gpu::Buffer staging(context, texels.size() * sizeof(uint16_t), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                        gpu::MemoryUsage::Upload);
    staging.upload(texels.data(), texels.size() * sizeof(uint16_t));
    const gpu::ComputePipeline downsample(context, "environment_downsample.comp");
    const gpu::ComputePipeline specularFilter(context, "environment_prefilter.comp", {{0, 0u}});
    const gpu::ComputePipeline irradianceFilter(context, "environment_prefilter.comp", {{0, 1u}});

    RenderGraph graph({irradiance_->desc().width, irradiance_->desc().height});
    BufferHandle upload = graph.importBuffer("environment-upload", staging, ImportedState::hostWritten());
    TextureHandle radiance = graph.importTexture("environment-radiance", *radiance_, bakedForSampling());
    TextureHandle specular = graph.importTexture("environment-specular", *specular_, bakedForSampling());
    TextureHandle irradiance =
        graph.importTexture("environment-irradiance", *irradiance_, bakedForSampling());
    graph.addPass(
        "environment-upload", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.read(upload, Access::TransferSrc);
            radiance = b.copyDestination(radiance);
        },
        [&, upload, radiance](PassContext& ctx) {
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {image.width, image.height, 1};
            vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(upload), ctx.image(radiance).handle(),
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    for (uint32_t mip = 1; mip < radiance_->desc().mipLevels; ++mip)
        graph.addPass(
            "environment-radiance-mip" + std::to_string(mip), PassKind::Compute,
            [&](PassBuilder& b) {
                b.readStorage(radiance, SubresourceRange::mip(mip - 1));
                radiance = b.writeStorage(radiance, SubresourceRange::mip(mip));
            },
            [&downsample, radiance, mip](PassContext& ctx) {
                ctx.bindPipeline(downsample)
                    .bindMip("sourceImage", radiance, mip - 1)
                    .bindMip("destinationImage", radiance, mip)
                    .commit();
                dispatchFor(ctx.cmd(), ctx.extent(radiance, mip));
            });
    auto prefilter = [&](const std::string& name, const gpu::ComputePipeline& pipeline, TextureHandle& target,
                         uint32_t mip, PrefilterParams params) {
        graph.addPass(
            name, PassKind::Compute,
            [&](PassBuilder& b) {
                b.sample(radiance);
                target = b.writeStorage(target, SubresourceRange::mip(mip));
            },
            [this, &pipeline, radiance, target, mip, params](PassContext& ctx) {
                // The environment's own sampler (linear mips, repeating around the horizon).
                ctx.bindPipeline(pipeline)
                    .bindExternal("radianceTexture", ctx.view(radiance), VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL,
                                  sampler_)
                    .bindMip("destinationImage", target, mip)
                    .pushConstants(params)
                    .commit();
                dispatchFor(ctx.cmd(), ctx.extent(target, mip));
            });
    };
    for (uint32_t mip = 0; mip < kEnvironmentSpecularLevels; ++mip)
        prefilter("environment-specular-mip" + std::to_string(mip), specularFilter, specular, mip,
                  {float(mip) / float(kEnvironmentSpecularLevels - 1), kEnvironmentSpecularSamples});
    prefilter("environment-irradiance", irradianceFilter, irradiance, 0,
              {1.0f, kEnvironmentIrradianceSamples});

    GraphExecutor executor(context, 1);
    executor.execute(graph);
}

gpu::SpecializationConstant environmentConstant(const EnvironmentMap* map) {
    return {kEnvironmentConstantId, map ? 1u : 0u};
}

void bindEnvironment(graph::PassBindings& bindings, const EnvironmentMap* map, VkImageView standIn,
                     VkSampler standInSampler) {
    const VkImageLayout ro = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
    const char* names[3] = {"environmentRadianceMap", "environmentSpecularMap", "environmentIrradianceMap"};
    const gpu::Image* images[3] = {map ? &map->radiance() : nullptr, map ? &map->specular() : nullptr,
                                   map ? &map->irradiance() : nullptr};
    for (int i = 0; i < 3; ++i)
        bindings.bindExternal(names[i], map ? images[i]->view() : standIn, ro,
                              map ? map->sampler() : standInSampler);
}

} // namespace glint::passes
