#pragma once
#include "graph/compiler.h"
#include "graph/render_graph.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glint::bench {

// A frame-like graph: every pass writes one or two new textures and samples up to
// `fanIn` outputs of the last 16 passes (what real frames look like: short-range
// dependencies, a few long ones); one pass in eight is a graphics pass; the last pass
// writes the imported output. Deterministic for a given random-number seed value.
//
// The random choices are made once, here; declare() then declares the same frame into a
// RenderGraph as often as asked, the way an engine's frame code does every frame (names
// are the frame code's own strings, like the literals of real passes).
class SyntheticFrame {
public:
    SyntheticFrame(uint32_t passes, uint32_t fanIn, uint32_t seed);
    // Resets `g` and declares the frame into it.
    void declare(graph::RenderGraph& g) const;
    uint32_t passCount() const { return static_cast<uint32_t>(passes_.size()); }

private:
    struct Texture {
        std::string name;
        VkFormat format;
        float scale;
    };
    struct Pass {
        std::string name;
        bool graphics = false;
        uint32_t firstWrite = 0, writeCount = 0; // into textures_ (and the handles of the frame)
        uint32_t firstRead = 0, readCount = 0;   // into reads_: indices of earlier textures
        bool last = false;
    };
    std::vector<Texture> textures_;
    std::vector<uint32_t> reads_;
    std::vector<Pass> passes_;
    mutable std::vector<graph::TextureHandle> handles_; // per texture, this frame's newest
};

// A RenderGraph holding one SyntheticFrame.
graph::RenderGraph syntheticGraph(uint32_t passes, uint32_t fanIn, uint32_t seed);

// Fake memory requirements for compile-only runs (no device).
graph::MemoryRequirements syntheticRequirements(graph::ResourceId, const graph::ResourceDecl& decl,
                                                const graph::ResourcePlan& plan);

} // namespace glint::bench
