#pragma once
// The glint part of glint-host: each frame a render graph over the host's own images
// (imported as raw VkImage/VkImageView), with glint's Hi-Z (hiz tracer only), SSR and
// composite passes, recorded into the host's command buffer. glint places every barrier
// between its passes and leaves each host image in the state the import declares.
#include "composite/composite_pass.h"
#include "graph/executor.h"
#include "hiz/hiz_pass.h"
#include "host_targets.h"
#include "ssr/ssr_pass.h"

#include <memory>
#include <vector>

namespace glint::host {

class GlintPost {
public:
    GlintPost(gpu::Context& glint, uint32_t framesInFlight);

    // Records this frame's glint passes into `cmd` (the host has begun it and recorded
    // its forward pass; it ends and submits it). The frame framesInFlight earlier has
    // completed: the host waited on that slot's fence.
    void record(VkCommandBuffer cmd, uint32_t slot, const HostTargets& targets,
                const passes::SsrCamera& camera, const passes::SsrSettings& settings);

    graph::GraphExecutor& executor() { return executor_; }

private:
    graph::GraphExecutor executor_;
    const passes::HiZPass hiz_;
    const passes::SsrPass ssr_;
    const passes::CompositePass composite_;
    // Each slot's graph stays alive until the slot is recorded again (its frame has completed).
    std::vector<std::unique_ptr<graph::RenderGraph>> graphs_;
};

} // namespace glint::host
