#pragma once
// Short, stable names for the Vulkan values in a plan, for exports and golden texts.
#include <string>
#include <vulkan/vulkan.h>

namespace glint::graph {

std::string layoutName(VkImageLayout layout);
std::string stageNames(VkPipelineStageFlags2 stages); // "COMPUTE|FRAGMENT" or "NONE"
std::string accessNames(VkAccessFlags2 access);       // "SHADER_STORAGE_WRITE|..." or "NONE"
std::string loadOpName(VkAttachmentLoadOp op);
std::string storeOpName(VkAttachmentStoreOp op);

} // namespace glint::graph
