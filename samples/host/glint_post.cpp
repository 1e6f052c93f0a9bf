#include "glint_post.h"

#include "common/frame_entries.h"
#include "graph/blackboard.h"

namespace glint::host {
namespace {

graph::ExternalImage external(const HostImage& image) {
    graph::ExternalImage e;
    e.image = image.image;
    e.view = image.view; // depth: the depth-only view SSR and Hi-Z sample
    e.format = image.format;
    e.extent = {image.width, image.height};
    e.usage = image.usage;
    return e;
}

// A target the host's forward pass has just written as an attachment. glint leaves it
// read-only afterwards; the host's next frame discards it (old layout UNDEFINED) after
// all commands, so no access needs to be made visible.
graph::ImportedState writtenByHost(VkImageLayout layout, VkPipelineStageFlags2 stage, VkAccessFlags2 access) {
    graph::ImportedState s;
    s.initialLayout = layout;
    s.initialStage = stage;
    s.initialAccess = access;
    s.finalLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    s.finalAccess = VK_ACCESS_2_NONE;
    return s;
}

// The 8-bit output: no content to keep, written after the host's copy of the previous
// frame (a transfer read) and left for the host to copy out.
graph::ImportedState outputState() {
    graph::ImportedState s;
    s.hasContent = false;
    s.initialStage = VK_PIPELINE_STAGE_2_COPY_BIT;
    s.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    s.finalStage = VK_PIPELINE_STAGE_2_COPY_BIT;
    s.finalAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
    return s;
}

} // namespace

GlintPost::GlintPost(gpu::Context& glint, uint32_t framesInFlight)
    : executor_(glint, framesInFlight), hiz_(glint), ssr_(glint), composite_(glint), graphs_(framesInFlight) {
}

void GlintPost::record(VkCommandBuffer cmd, uint32_t slot, const HostTargets& targets,
                       const passes::SsrCamera& camera, const passes::SsrSettings& settings) {
    auto graph =
        std::make_unique<graph::RenderGraph>(graph::Extent{targets.color.width, targets.color.height});
    graph::RenderGraph& g = *graph;
    constexpr VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    constexpr VkAccessFlags2 colorWrite = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    constexpr VkImageLayout colorLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    const auto color = g.importTexture("host-color", external(targets.color),
                                       writtenByHost(colorLayout, colorStage, colorWrite));
    const auto specular = g.importTexture("host-specular", external(targets.specular),
                                          writtenByHost(colorLayout, colorStage, colorWrite));
    const auto normalMask = g.importTexture("host-normal", external(targets.normalMask),
                                            writtenByHost(colorLayout, colorStage, colorWrite));
    const auto depth = g.importTexture("host-depth", external(targets.depth),
                                       writtenByHost(targets.depthLayout(),
                                                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                         VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                                                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT));
    const auto output = g.importTexture("host-output", external(targets.output), outputState());

    // The host publishes its own targets under the keys glint's passes look up
    // (common/frame_entries.h); each pass then finds its inputs by name, whoever made them.
    graph::Blackboard bb;
    bb.put(passes::kSceneColor, color, "host");
    bb.put(passes::kSpecular, specular, "host");
    bb.put(passes::kNormalMask, normalMask, "host");
    bb.put(passes::kDepth, depth, "host");
    bb.put(passes::kOutput, output, "host");
    bb.put(passes::kSsrCamera, camera, "host");
    if (settings.tracer == passes::SsrTracer::HiZ)
        hiz_.addTo(g, bb, {.convention = camera.depth});
    ssr_.addTo(g, bb, settings);
    composite_.addTo(g, bb);

    executor_.record(g, cmd); // barriers, passes, timestamps: no GPU wait
    graphs_[slot] = std::move(graph);
}

} // namespace glint::host
