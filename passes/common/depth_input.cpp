#include "common/depth_input.h"

#include "core/error.h"

namespace glint::passes {

void checkDepthInput(const graph::RenderGraph& graph, graph::TextureHandle depth, const std::string& pass) {
    if (!depth.valid() || depth.id >= graph.desc().resources.size())
        throw Error(pass + ": the depth input is not a valid texture handle");
    const graph::ResourceDecl& decl = graph.desc().resources[depth.id];
    switch (decl.texture.format) {
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_R32_SFLOAT:
        return;
    default:
        throw Error(pass + ": depth input '" + decl.name + "' has VkFormat " +
                    std::to_string(static_cast<int>(decl.texture.format)) +
                    "; accepted: D32_SFLOAT, D24_UNORM_S8_UINT, D16_UNORM (or an R32_SFLOAT copy)");
    }
}

} // namespace glint::passes
