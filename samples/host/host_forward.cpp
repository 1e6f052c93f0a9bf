#include "host_forward.h"

#include <cstring>

namespace glint::host {
namespace {

VkImageMemoryBarrier2 discardToAttachment(const HostImage& image, VkImageLayout layout) {
    const bool depth = isDepthFormat(image.format);
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    // After whatever the previous frame (glint's passes) did with it; old content is dropped.
    b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.dstStageMask =
        depth ? VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT
              : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    b.dstAccessMask =
        depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT
              : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image.image;
    VkImageAspectFlags aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    if (hasStencil(image.format))
        aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    return b;
}

VkRenderingAttachmentInfo colorAttachment(const HostImage& image) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = image.view;
    a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // the background covers every pixel
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    return a;
}

} // namespace

HostForward::HostForward(const HostVulkan& vulkan, const HostTargets& targets, uint32_t slots)
    : device_(vulkan.device()), pipelines_(vulkan.device(), targets.formats()) {
    white_ = createImage(vulkan.physicalDevice(), device_, VK_FORMAT_R8G8B8A8_SRGB, 1, 1,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    vulkan.submitOnce([&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        b.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
        b.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = white_.image;
        b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.imageMemoryBarrierCount = 1;
        dep.pImageMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &dep);
        const VkClearColorValue one{{1.0f, 1.0f, 1.0f, 1.0f}};
        vkCmdClearColorImage(cmd, white_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1,
                             &b.subresourceRange);
        b.srcStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
        b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
        b.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_LINEAR;
    vkCheck(vkCreateSampler(device_, &samplerInfo, nullptr, &sampler_), "vkCreateSampler");

    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, slots}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = slots;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    vkCheck(vkCreateDescriptorPool(device_, &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");
    for (uint32_t s = 0; s < slots; ++s) {
        uniforms_.push_back(createHostBuffer(vulkan.physicalDevice(), device_, sizeof(scene::FrameUniforms),
                                             VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
        const VkDescriptorSetLayout layout = pipelines_.setLayout();
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = pool_;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &layout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        vkCheck(vkAllocateDescriptorSets(device_, &alloc, &set), "vkAllocateDescriptorSets");
        sets_.push_back(set);
        const VkDescriptorBufferInfo buffer{uniforms_.back().buffer, 0, sizeof(scene::FrameUniforms)};
        const VkDescriptorImageInfo image{sampler_, white_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                          {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
        writes[0].dstSet = writes[1].dstSet = set;
        writes[0].dstBinding = 0;
        writes[0].descriptorCount = 1;
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &buffer;
        writes[1].dstBinding = 1;
        writes[1].descriptorCount = 1;
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[1].pImageInfo = &image;
        vkUpdateDescriptorSets(device_, 2, writes, 0, nullptr);
    }
}

HostForward::~HostForward() {
    for (HostBuffer& b : uniforms_)
        destroyBuffer(device_, b);
    vkDestroyDescriptorPool(device_, pool_, nullptr);
    vkDestroySampler(device_, sampler_, nullptr);
    destroyImage(device_, white_);
}

void HostForward::record(VkCommandBuffer cmd, uint32_t slot, const HostTargets& targets,
                         const HostScene& scene, const scene::FrameUniforms& uniforms) {
    std::memcpy(uniforms_[slot].mapped, &uniforms, sizeof(uniforms)); // coherent: visible at submit

    const VkImageMemoryBarrier2 barriers[] = {
        discardToAttachment(targets.color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        discardToAttachment(targets.specular, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        discardToAttachment(targets.normalMask, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        discardToAttachment(targets.depth, targets.depthLayout())};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 4;
    dep.pImageMemoryBarriers = barriers;
    vkCmdPipelineBarrier2(cmd, &dep);

    const VkRenderingAttachmentInfo colors[] = {colorAttachment(targets.color),
                                                colorAttachment(targets.specular),
                                                colorAttachment(targets.normalMask)};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = targets.depth.attachmentView;
    depth.imageLayout = targets.depthLayout();
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {targets.reversedZ ? 0.0f : 1.0f, 0}; // the far plane
    VkRenderingAttachmentInfo stencil = depth; // D24S8: the unused stencil aspect, cleared and dropped
    stencil.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {targets.color.width, targets.color.height}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 3;
    rendering.pColorAttachments = colors;
    rendering.pDepthAttachment = &depth;
    if (hasStencil(targets.depth.format))
        rendering.pStencilAttachment = &stencil;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(targets.color.width), float(targets.color.height),
                              0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &rendering.renderArea);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout(), 0, 1, &sets_[slot], 0,
                            nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.sky());
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.scene());
    scene.draw(cmd, pipelines_.layout());
    vkCmdEndRendering(cmd);
}

} // namespace glint::host
