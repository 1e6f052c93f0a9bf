#include "imgui_pipeline.h"

#include "glint_view_shaders_shaders.h"
#include "gpu/shader_library.h"

#include <cstddef>
#include <imgui.h>

namespace glint::view {
namespace {

const gpu::ShaderLibrary& viewShaders() {
    static const gpu::ShaderLibrary library("glint-view", embedded::glint_view_shaders());
    return library;
}

} // namespace

gpu::GraphicsPipelineDesc imguiPipelineDesc(VkFormat colorFormat) {
    gpu::GraphicsPipelineDesc d;
    d.vertexShader = "imgui.vert";
    d.fragmentShader = "imgui.frag";
    d.vertexSpirv = viewShaders().find("imgui.vert");
    d.fragmentSpirv = viewShaders().find("imgui.frag");
    d.vertexLayout.bindings = {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.vertexLayout.attributes = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, static_cast<uint32_t>(offsetof(ImDrawVert, pos))},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, static_cast<uint32_t>(offsetof(ImDrawVert, uv))},
        {2, 0, VK_FORMAT_R8G8B8A8_UNORM, static_cast<uint32_t>(offsetof(ImDrawVert, col))}};
    d.colorFormats = {colorFormat};
    d.blend = gpu::BlendMode::Alpha;
    return d;
}

} // namespace glint::view
