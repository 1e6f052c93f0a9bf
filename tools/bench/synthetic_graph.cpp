#include "synthetic_graph.h"

#include "gpu/format.h"

#include <algorithm>
#include <random>

namespace glint::bench {

using namespace graph;

// The random numbers are drawn in the order the first version of this benchmark drew them
// while declaring, so the graph (and every figure measured on it) is the same as before.
SyntheticFrame::SyntheticFrame(uint32_t passCount, uint32_t fanIn, uint32_t seed) {
    std::mt19937 rng(seed);
    const VkFormat formats[] = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_SFLOAT,
                                VK_FORMAT_R32_SFLOAT};
    const float scales[] = {1.0f, 0.5f, 0.25f};
    std::vector<uint32_t> recent; // textures written so far, in order
    for (uint32_t p = 0; p < passCount; ++p) {
        Pass pass;
        pass.name = "pass" + std::to_string(p);
        pass.last = p + 1 == passCount;
        pass.graphics = rng() % 8 == 0;
        const uint32_t writes = 1 + rng() % 2;
        const float scale = scales[rng() % 3];
        pass.firstWrite = static_cast<uint32_t>(textures_.size());
        for (uint32_t w = 0; w < writes && !pass.last; ++w)
            textures_.push_back(
                {"t" + std::to_string(p) + "_" + std::to_string(w), formats[rng() % 3], scale});
        pass.writeCount = static_cast<uint32_t>(textures_.size()) - pass.firstWrite;
        pass.firstRead = static_cast<uint32_t>(reads_.size());
        const uint32_t reads = recent.empty() ? 0 : 1 + rng() % fanIn;
        std::vector<uint32_t> used;
        for (uint32_t r = 0; r < reads; ++r) {
            const uint32_t window = std::min<uint32_t>(16, static_cast<uint32_t>(recent.size()));
            const uint32_t pick = static_cast<uint32_t>(recent.size()) - 1 - rng() % window;
            if (std::find(used.begin(), used.end(), pick) == used.end()) {
                used.push_back(pick);
                reads_.push_back(recent[pick]);
            }
        }
        pass.readCount = static_cast<uint32_t>(reads_.size()) - pass.firstRead;
        for (uint32_t w = 0; w < pass.writeCount; ++w)
            recent.push_back(pass.firstWrite + w);
        passes_.push_back(std::move(pass));
    }
    handles_.resize(textures_.size());
}

void SyntheticFrame::declare(RenderGraph& g) const {
    g.reset({1920, 1080});
    ImportedState present;
    present.hasContent = false;
    present.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    TextureHandle output = g.importTexture("output", VK_FORMAT_R8G8B8A8_UNORM, {1920, 1080}, 1, present);
    for (const Pass& pass : passes_) {
        for (uint32_t w = pass.firstWrite; w < pass.firstWrite + pass.writeCount; ++w)
            handles_[w] = g.createTexture(
                textures_[w].name,
                {textures_[w].format, TextureSize::relative(textures_[w].scale, textures_[w].scale)});
        g.addPass(
            pass.name, pass.graphics ? PassKind::Graphics : PassKind::Compute,
            [&](PassBuilder& b) {
                for (uint32_t r = pass.firstRead; r < pass.firstRead + pass.readCount; ++r)
                    b.sample(handles_[reads_[r]]);
                for (uint32_t w = pass.firstWrite; w < pass.firstWrite + pass.writeCount; ++w)
                    handles_[w] =
                        pass.graphics ? b.colorAttachment(handles_[w]) : b.writeStorage(handles_[w]);
                if (pass.last)
                    output = b.writeStorage(output);
            },
            [](PassContext&) {});
    }
}

RenderGraph syntheticGraph(uint32_t passes, uint32_t fanIn, uint32_t seed) {
    RenderGraph g({1920, 1080});
    SyntheticFrame(passes, fanIn, seed).declare(g);
    return g;
}

MemoryRequirements syntheticRequirements(ResourceId, const ResourceDecl& decl, const ResourcePlan& plan) {
    const VkDeviceSize bytes = VkDeviceSize(plan.extent.width) * plan.extent.height *
                               gpu::formatInfo(decl.texture.format).bytesPerTexel;
    return {(bytes + 65535) / 65536 * 65536, 65536, 0b111};
}

} // namespace glint::bench
