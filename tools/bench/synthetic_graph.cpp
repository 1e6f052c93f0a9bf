#include "synthetic_graph.h"

#include "gpu/format.h"

#include <random>

namespace glint::bench {

using namespace graph;

RenderGraph syntheticGraph(uint32_t passCount, uint32_t fanIn, uint32_t seed) {
    std::mt19937 rng(seed);
    RenderGraph g({1920, 1080});
    ImportedState present;
    present.hasContent = false;
    present.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    auto output = g.importTexture("output", VK_FORMAT_R8G8B8A8_UNORM, {1920, 1080}, 1, present);
    std::vector<TextureHandle> recent;
    const VkFormat formats[] = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_SFLOAT,
                                VK_FORMAT_R32_SFLOAT};
    const float scales[] = {1.0f, 0.5f, 0.25f};
    for (uint32_t p = 0; p < passCount; ++p) {
        const bool last = p + 1 == passCount;
        const bool graphics = rng() % 8 == 0;
        const uint32_t writes = 1 + rng() % 2;
        const float scale = scales[rng() % 3];
        std::vector<TextureHandle> made;
        for (uint32_t w = 0; w < writes && !last; ++w)
            made.push_back(g.createTexture("t" + std::to_string(p) + "_" + std::to_string(w),
                                           {formats[rng() % 3], TextureSize::relative(scale, scale)}));
        g.addPass(
            "pass" + std::to_string(p), graphics ? PassKind::Graphics : PassKind::Compute,
            [&](PassBuilder& b) {
                const uint32_t reads = recent.empty() ? 0 : 1 + rng() % fanIn;
                std::vector<uint32_t> used;
                for (uint32_t r = 0; r < reads; ++r) {
                    const uint32_t window = std::min<uint32_t>(16, static_cast<uint32_t>(recent.size()));
                    const uint32_t pick = static_cast<uint32_t>(recent.size()) - 1 - rng() % window;
                    if (std::find(used.begin(), used.end(), pick) == used.end()) {
                        used.push_back(pick);
                        b.sample(recent[pick]);
                    }
                }
                for (auto& t : made)
                    t = graphics ? b.colorAttachment(t) : b.writeStorage(t);
                if (last)
                    output = b.writeStorage(output);
            },
            [](PassContext&) {});
        for (auto& t : made)
            recent.push_back(t);
    }
    return g;
}

MemoryRequirements syntheticRequirements(ResourceId, const ResourceDecl& decl, const ResourcePlan& plan) {
    const VkDeviceSize bytes = VkDeviceSize(plan.extent.width) * plan.extent.height *
                               gpu::formatInfo(decl.texture.format).bytesPerTexel;
    return {(bytes + 65535) / 65536 * 65536, 65536, 0b111};
}

} // namespace glint::bench
