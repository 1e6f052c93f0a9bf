#pragma once
// Compute and graphics pipelines over one push-descriptor set and push constants, their
// layouts reflected from the shaders.
// Push descriptors (VK_KHR_push_descriptor, on lavapipe and every desktop driver) let a
// pass bind its graph resources at record time without descriptor pools.
#include "gpu/shader_reflection.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace glint::gpu {

class Context;

// Specialization constants: id -> 32-bit value (int, uint, bool or float bits).
struct SpecializationConstant {
    uint32_t id;
    uint32_t value;
};

// The descriptor set layout (one push-descriptor set) and push-constant range of a
// pipeline, both made from its shaders' reflection (gpu/shader_reflection.h).
class PipelineLayout {
public:
    PipelineLayout(Context& context, const ShaderInterface& shaders, VkShaderStageFlags stages);
    ~PipelineLayout();
    PipelineLayout(const PipelineLayout&) = delete;
    PipelineLayout& operator=(const PipelineLayout&) = delete;

    VkPipelineLayout handle() const { return layout_; }
    VkShaderStageFlags stages() const { return stages_; }

private:
    VkDevice device_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkShaderStageFlags stages_;
};

// What compute and graphics pipelines share: the reflected interface, the layout made
// from it, the VkPipeline and its bind point. Passes bind through this type
// (graph::PassContext::bind) whichever kind it is.
class Pipeline {
public:
    ~Pipeline();
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_.handle(); }
    VkShaderStageFlags stages() const { return layout_.stages(); }
    VkPipelineBindPoint bindPoint() const { return bindPoint_; }
    const ShaderInterface& shaderInterface() const { return interface_; }

protected:
    Pipeline(Context& context, ShaderInterface shaders, VkShaderStageFlags stages,
             VkPipelineBindPoint bindPoint);
    // Takes ownership of `pipeline` and names it for debuggers.
    void adopt(Context& context, VkPipeline pipeline);

private:
    VkDevice device_;
    ShaderInterface interface_;
    PipelineLayout layout_;
    VkPipelineBindPoint bindPoint_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

class ComputePipeline : public Pipeline {
public:
    // One of glint's embedded shaders by name.
    ComputePipeline(Context& context, const std::string& shader,
                    const std::vector<SpecializationConstant>& constants = {});
    // From SPIR-V the caller holds (its own shader library, a file it loaded); `name` only
    // labels errors and debug names. The span is read during construction only.
    ComputePipeline(Context& context, std::span<const uint32_t> spirv,
                    const std::vector<SpecializationConstant>& constants = {},
                    const std::string& name = "spirv");
};

struct VertexLayout {
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
};

// Colour blending of every attachment: Opaque writes the fragment's colour, Alpha blends
// it over the attachment (premultiplied by the fragment's alpha, as Dear ImGui draws).
enum class BlendMode { Opaque, Alpha };

struct GraphicsPipelineDesc {
    // glint's embedded shaders by name, or (when the spans are set) the caller's SPIR-V,
    // the names then only label errors.
    std::string vertexShader;
    std::string fragmentShader;
    std::span<const uint32_t> vertexSpirv;
    std::span<const uint32_t> fragmentSpirv;
    VertexLayout vertexLayout; // empty: vertices are generated in the shader
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    BlendMode blend = BlendMode::Opaque;
    // Viewport and scissor are always dynamic: the graph sets both to the render extent
    // before the pass; a pass that clips (a UI) sets its own scissor per draw.
    std::vector<SpecializationConstant> constants;
};

class GraphicsPipeline : public Pipeline {
public:
    GraphicsPipeline(Context& context, const GraphicsPipelineDesc& desc);
};

// Collects descriptor writes and pushes them in one vkCmdPushDescriptorSetKHR call. The
// low-level layer under graph::PassBindings, which passes use: it checks names, types and
// completeness against the shader and takes every image layout from the graph's plan.
class DescriptorWriter {
public:
    DescriptorWriter& sampledImage(uint32_t binding, VkImageView view, VkSampler sampler,
                                   VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    DescriptorWriter& storageImage(uint32_t binding, VkImageView view,
                                   VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL);
    // Every element of an arrayed binding, in one write (element i = views[i]).
    DescriptorWriter& storageImageArray(uint32_t binding, const VkImageView* views, uint32_t count,
                                        VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL);
    DescriptorWriter& uniformBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                    VkDeviceSize range);
    DescriptorWriter& storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                    VkDeviceSize range);
    void push(Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint, VkPipelineLayout layout);

private:
    DescriptorWriter& add(uint32_t binding, VkDescriptorType type);
    // Fixed capacity keeps the pointers inside writes_ stable while they are added.
    static constexpr std::size_t kMaxWrites = 16;
    VkWriteDescriptorSet writes_[kMaxWrites]{};
    VkDescriptorImageInfo images_[kMaxWrites]{};
    VkDescriptorBufferInfo buffers_[kMaxWrites]{};
    std::size_t count_ = 0;
    static constexpr std::size_t kMaxArrayImages = 32;
    VkDescriptorImageInfo arrayImages_[kMaxArrayImages]{};
    std::size_t arrayImageCount_ = 0;
};

} // namespace glint::gpu
