#include "gpu/pipeline.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/debug_name.h"
#include "gpu/shader_library.h"
#include "gpu/vk_check.h"

#include <string>

namespace glint::gpu {
namespace {

class ShaderModule {
public:
    // `code` empty: glint's own embedded shader of that name.
    ShaderModule(VkDevice device, const std::string& name, std::span<const uint32_t> code = {})
        : device_(device) {
        if (code.empty())
            code = embeddedShader(name);
        if (code.size() < 5 || code[0] != 0x07230203u)
            throw Error("shader '" + name + "' is not SPIR-V (" + std::to_string(code.size_bytes()) +
                        " bytes)");
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = code.size_bytes();
        info.pCode = code.data();
        check(vkCreateShaderModule(device, &info, nullptr, &module_), "vkCreateShaderModule(" + name + ")");
    }
    ~ShaderModule() { vkDestroyShaderModule(device_, module_, nullptr); }
    VkShaderModule handle() const { return module_; }

private:
    VkDevice device_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

struct Specialization {
    explicit Specialization(const std::vector<SpecializationConstant>& constants) {
        for (std::size_t i = 0; i < constants.size(); ++i) {
            entries.push_back({constants[i].id, static_cast<uint32_t>(i * 4), 4});
            data.push_back(constants[i].value);
        }
        info.mapEntryCount = static_cast<uint32_t>(entries.size());
        info.pMapEntries = entries.data();
        info.dataSize = data.size() * 4;
        info.pData = data.data();
    }
    const VkSpecializationInfo* get() const { return entries.empty() ? nullptr : &info; }
    std::vector<VkSpecializationMapEntry> entries;
    std::vector<uint32_t> data;
    VkSpecializationInfo info{};
};

// The shader's SPIR-V, glint's embedded one when the caller gave none.
std::span<const uint32_t> spirvOf(const std::string& name, std::span<const uint32_t> code) {
    return code.empty() ? embeddedShader(name) : code;
}

VkPipelineShaderStageCreateInfo stageInfo(VkShaderStageFlagBits stage, VkShaderModule module,
                                          const VkSpecializationInfo* spec) {
    return {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, stage, module, "main", spec};
}

VkPipelineColorBlendAttachmentState blendState(BlendMode mode) {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                       VK_COLOR_COMPONENT_A_BIT;
    if (mode == BlendMode::Alpha) {
        // Colour blends by source alpha, alpha accumulates (Dear ImGui's convention).
        b.blendEnable = VK_TRUE;
        b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.colorBlendOp = VK_BLEND_OP_ADD;
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    return b;
}

ShaderInterface graphicsInterface(const GraphicsPipelineDesc& desc) {
    return mergeInterfaces(
        reflectShader(spirvOf(desc.vertexShader, desc.vertexSpirv), desc.vertexShader),
        reflectShader(spirvOf(desc.fragmentShader, desc.fragmentSpirv), desc.fragmentShader));
}

} // namespace

PipelineLayout::PipelineLayout(Context& context, const ShaderInterface& shaders, VkShaderStageFlags stages)
    : device_(context.device()), stages_(stages) {
    std::vector<VkDescriptorSetLayoutBinding> vkBindings;
    for (const ShaderBinding& b : shaders.bindings)
        vkBindings.push_back({b.binding, b.type, b.count, stages, nullptr});
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = static_cast<uint32_t>(vkBindings.size());
    setInfo.pBindings = vkBindings.data();
    check(vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &setLayout_),
          "vkCreateDescriptorSetLayout(" + shaders.shader + ")");

    VkPushConstantRange range{stages, 0, shaders.pushConstantBytes};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &setLayout_;
    info.pushConstantRangeCount = shaders.pushConstantBytes > 0 ? 1 : 0;
    info.pPushConstantRanges = &range;
    const VkResult r = vkCreatePipelineLayout(device_, &info, nullptr, &layout_);
    if (r != VK_SUCCESS) {
        vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
        check(r, "vkCreatePipelineLayout(" + shaders.shader + ")");
    }
}

PipelineLayout::~PipelineLayout() {
    vkDestroyPipelineLayout(device_, layout_, nullptr);
    vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
}

Pipeline::Pipeline(Context& context, ShaderInterface shaders, VkShaderStageFlags stages,
                   VkPipelineBindPoint bindPoint)
    : device_(context.device()), interface_(std::move(shaders)), layout_(context, interface_, stages),
      bindPoint_(bindPoint) {}

Pipeline::~Pipeline() {
    vkDestroyPipeline(device_, pipeline_, nullptr);
}

void Pipeline::adopt(Context& context, VkPipeline pipeline) {
    pipeline_ = pipeline;
    setDebugName(context, VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), interface_.shader);
}

ComputePipeline::ComputePipeline(Context& context, const std::string& shader,
                                 const std::vector<SpecializationConstant>& constants)
    : ComputePipeline(context, std::span<const uint32_t>{}, constants, shader) {}

ComputePipeline::ComputePipeline(Context& context, std::span<const uint32_t> spirv,
                                 const std::vector<SpecializationConstant>& constants,
                                 const std::string& shader)
    : Pipeline(context, reflectShader(spirvOf(shader, spirv), shader), VK_SHADER_STAGE_COMPUTE_BIT,
               VK_PIPELINE_BIND_POINT_COMPUTE) {
    ShaderModule module(context.device(), shader, spirv);
    Specialization spec(constants);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = stageInfo(VK_SHADER_STAGE_COMPUTE_BIT, module.handle(), spec.get());
    info.layout = layout();
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
          "vkCreateComputePipelines(" + shader + ")");
    adopt(context, pipeline);
}

GraphicsPipeline::GraphicsPipeline(Context& context, const GraphicsPipelineDesc& desc)
    : Pipeline(context, graphicsInterface(desc), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
               VK_PIPELINE_BIND_POINT_GRAPHICS) {
    ShaderModule vertex(context.device(), desc.vertexShader, desc.vertexSpirv);
    ShaderModule fragment(context.device(), desc.fragmentShader, desc.fragmentSpirv);
    Specialization spec(desc.constants);
    const VkPipelineShaderStageCreateInfo stages[2] = {
        stageInfo(VK_SHADER_STAGE_VERTEX_BIT, vertex.handle(), spec.get()),
        stageInfo(VK_SHADER_STAGE_FRAGMENT_BIT, fragment.handle(), spec.get())};

    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = static_cast<uint32_t>(desc.vertexLayout.bindings.size());
    vertexInput.pVertexBindingDescriptions = desc.vertexLayout.bindings.data();
    vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(desc.vertexLayout.attributes.size());
    vertexInput.pVertexAttributeDescriptions = desc.vertexLayout.attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode;
    raster.frontFace = desc.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depthTest;
    depth.depthWriteEnable = desc.depthWrite;
    depth.depthCompareOp = desc.depthCompare;
    const std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorFormats.size(),
                                                                  blendState(desc.blend));
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<uint32_t>(blends.size());
    blend.pAttachments = blends.data();
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<uint32_t>(desc.colorFormats.size());
    rendering.pColorAttachmentFormats = desc.colorFormats.data();
    rendering.depthAttachmentFormat = desc.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout();
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
          "vkCreateGraphicsPipelines(" + desc.vertexShader + ", " + desc.fragmentShader + ")");
    adopt(context, pipeline);
}

DescriptorWriter& DescriptorWriter::add(uint32_t binding, VkDescriptorType type) {
    if (count_ == kMaxWrites)
        throw Error("DescriptorWriter holds at most " + std::to_string(kMaxWrites) + " descriptor writes");
    VkWriteDescriptorSet& w = writes_[count_];
    w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    ++count_;
    return *this;
}

DescriptorWriter& DescriptorWriter::sampledImage(uint32_t binding, VkImageView view, VkSampler sampler,
                                                 VkImageLayout layout) {
    add(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    images_[count_ - 1] = {sampler, view, layout};
    writes_[count_ - 1].pImageInfo = &images_[count_ - 1];
    return *this;
}

DescriptorWriter& DescriptorWriter::storageImage(uint32_t binding, VkImageView view, VkImageLayout layout) {
    add(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    images_[count_ - 1] = {VK_NULL_HANDLE, view, layout};
    writes_[count_ - 1].pImageInfo = &images_[count_ - 1];
    return *this;
}

DescriptorWriter& DescriptorWriter::storageImageArray(uint32_t binding, const VkImageView* views,
                                                      uint32_t count, VkImageLayout layout) {
    if (arrayImageCount_ + count > kMaxArrayImages)
        throw Error("DescriptorWriter holds at most " + std::to_string(kMaxArrayImages) + " arrayed images");
    add(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    VkDescriptorImageInfo* infos = arrayImages_ + arrayImageCount_;
    for (uint32_t i = 0; i < count; ++i)
        infos[i] = {VK_NULL_HANDLE, views[i], layout};
    arrayImageCount_ += count;
    // One write from element 0: with one push-descriptor write per element, stores through
    // element 0 never reached its image on lavapipe (Mesa 22.3).
    writes_[count_ - 1].descriptorCount = count;
    writes_[count_ - 1].pImageInfo = infos;
    return *this;
}

DescriptorWriter& DescriptorWriter::uniformBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                  VkDeviceSize range) {
    add(binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
    buffers_[count_ - 1] = {buffer, offset, range};
    writes_[count_ - 1].pBufferInfo = &buffers_[count_ - 1];
    return *this;
}

DescriptorWriter& DescriptorWriter::storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                  VkDeviceSize range) {
    add(binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    buffers_[count_ - 1] = {buffer, offset, range};
    writes_[count_ - 1].pBufferInfo = &buffers_[count_ - 1];
    return *this;
}

void DescriptorWriter::push(Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                            VkPipelineLayout layout) {
    context.cmdPushDescriptorSet(cmd, bindPoint, layout, 0, static_cast<uint32_t>(count_), writes_);
}

} // namespace glint::gpu
