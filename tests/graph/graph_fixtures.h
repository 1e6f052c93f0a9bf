#pragma once
// Helpers for GPU-free graph tests: a RenderGraph whose passes record nothing, and fake
// memory requirements (bytes = texels * bytes per texel, 256-byte alignment).
#include "gpu/format.h"
#include "graph/compiler.h"
#include "graph/render_graph.h"

#include <gtest/gtest.h>
#include <string>

namespace glint::testing {

inline graph::MemoryRequirements fakeRequirements(graph::ResourceId, const graph::ResourceDecl& decl,
                                                  const graph::ResourcePlan& plan) {
    if (decl.kind == graph::ResourceKind::Buffer)
        return {(decl.buffer.size + 255) / 256 * 256, 256, 0b11};
    VkDeviceSize texels = 0;
    for (uint32_t m = 0; m < plan.mipLevels; ++m)
        texels += VkDeviceSize(std::max(1u, plan.extent.width >> m)) * std::max(1u, plan.extent.height >> m);
    const VkDeviceSize bytes = texels * gpu::formatInfo(decl.texture.format).bytesPerTexel * plan.layers;
    return {(bytes + 255) / 256 * 256, 256, 0b11};
}

inline graph::CompiledGraph compile(const graph::RenderGraph& g, bool aliasing = true) {
    graph::CompileOptions options;
    options.aliasing = aliasing;
    return graph::compileGraph(g.desc(), options, fakeRequirements);
}

inline std::string compileError(const graph::GraphDesc& desc) {
    try {
        graph::compileGraph(desc, {}, fakeRequirements);
    } catch (const graph::GraphError& e) {
        return e.what();
    }
    return "(no error)";
}

inline void noop(graph::PassContext&) {}

inline graph::TextureDesc rgba8() {
    return {VK_FORMAT_R8G8B8A8_UNORM, graph::TextureSize::relative(), 1, 1};
}
inline graph::TextureDesc depth32() {
    return {VK_FORMAT_D32_SFLOAT, graph::TextureSize::relative(), 1, 1};
}

std::string readTextFile(const std::string& path);
// Compares with tests/golden/<name>; GLINT_UPDATE_GOLDENS=1 rewrites the golden instead.
void expectMatchesGolden(const std::string& name, const std::string& actual);

} // namespace glint::testing
