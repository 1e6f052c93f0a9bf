#include "graph/detail/executor_checks.h"

#include "gpu/context.h"
#include "gpu/format.h"
#include "graph/compiler.h"

#include <algorithm>

namespace glint::graph {
namespace {

[[noreturn]] void fail(const ResourceDecl& r, const std::string& message) {
    throw GraphError("render graph: resource '" + r.name + "': " + message);
}

std::string mib(VkDeviceSize bytes) {
    return std::to_string(bytes / (1024 * 1024)) + " MiB";
}

// Lower bound of what the texture needs (texels of every mip times texel size); the real
// figure comes from Vulkan later, but that query already needs a valid image description.
VkDeviceSize estimatedBytes(const ResourceDecl& r, Extent e, uint32_t mips) {
    const VkDeviceSize texel = gpu::formatInfo(r.texture.format).bytesPerTexel;
    VkDeviceSize texels = 0;
    for (uint32_t m = 0; m < mips && m < 32; ++m) // extents are < 2^16, so 32 levels cover all
        texels += VkDeviceSize(std::max(1u, e.width >> m)) * std::max(1u, e.height >> m);
    return texels * texel * std::max(1u, r.texture.layers); // < 2^16 * 2^16 * 2 * 16 * 2^16
}

bool bound(const RenderGraph& graph, ResourceId import) {
    return graph.desc().resources[import].kind == ResourceKind::Texture
               ? graph.importedImage(import) != nullptr
               : graph.importedBuffer(import) != nullptr;
}

} // namespace

void failUnbound(const GraphDesc& desc, ResourceId import) {
    const ResourceDecl& r = desc.resources[import];
    if (r.kind == ResourceKind::Texture)
        fail(r, "imported by shape only (no image bound): such a graph can be compiled, not executed");
    fail(r, "imported without a buffer bound: such a graph can be compiled, not executed");
}

ResourceId firstUnboundImport(const RenderGraph& graph, const std::vector<ResourceId>& imports) {
    for (const ResourceId r : imports)
        if (!bound(graph, r))
            return r;
    return kInvalidId;
}

DeviceLimits deviceLimits(gpu::Context& context) {
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &maintenance3;
    vkGetPhysicalDeviceProperties2(context.physicalDevice(), &properties);
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &memory);
    DeviceLimits limits;
    limits.maxImageDimension2D = properties.properties.limits.maxImageDimension2D;
    limits.maxImageArrayLayers = properties.properties.limits.maxImageArrayLayers;
    limits.maxMemoryAllocationSize = maintenance3.maxMemoryAllocationSize;
    // Every device has a device-local heap; should one not, the largest heap stands in.
    VkDeviceSize anyHeap = 0;
    for (uint32_t h = 0; h < memory.memoryHeapCount; ++h) {
        anyHeap = std::max(anyHeap, memory.memoryHeaps[h].size);
        if (memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            limits.deviceLocalBytes = std::max(limits.deviceLocalBytes, memory.memoryHeaps[h].size);
    }
    if (limits.deviceLocalBytes == 0)
        limits.deviceLocalBytes = anyHeap;
    return limits;
}

void checkRunnable(const RenderGraph& graph, const DeviceLimits& limits) {
    const GraphDesc& desc = graph.desc();
    for (ResourceId id = 0; id < desc.resources.size(); ++id) {
        const ResourceDecl& r = desc.resources[id];
        if (r.imported && !bound(graph, id))
            failUnbound(desc, id);
        if (r.kind == ResourceKind::Buffer) {
            if (!r.imported && r.buffer.size > limits.maxMemoryAllocationSize)
                fail(r, "buffer of " + mib(r.buffer.size) + " exceeds the device's largest allocation (" +
                            mib(limits.maxMemoryAllocationSize) + ")");
            continue;
        }
        if (r.imported)
            continue; // it exists already
        const ResourceDecl& shape = r.historyOf < desc.resources.size() ? desc.resources[r.historyOf] : r;
        const Extent e = textureExtent(desc, shape);
        if (e.width > limits.maxImageDimension2D || e.height > limits.maxImageDimension2D)
            fail(r, "texture extent " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                        " exceeds the device limit maxImageDimension2D = " +
                        std::to_string(limits.maxImageDimension2D));
        if (shape.texture.layers > limits.maxImageArrayLayers)
            fail(r, std::to_string(shape.texture.layers) +
                        " array layers exceed the device limit maxImageArrayLayers = " +
                        std::to_string(limits.maxImageArrayLayers));
        const VkDeviceSize bytes = estimatedBytes(shape, e, textureMips(desc, shape));
        if (bytes > limits.maxMemoryAllocationSize)
            fail(r, "texture needs at least " + mib(bytes) + ", more than the device's largest allocation (" +
                        mib(limits.maxMemoryAllocationSize) + ")");
    }
}

void checkMemoryPlan(const GraphDesc& desc, const CompiledGraph& plan, const DeviceLimits& limits) {
    for (const MemoryBlockPlan& block : plan.memory.blocks) {
        if (block.size <= limits.maxMemoryAllocationSize)
            continue;
        std::string names;
        for (ResourceId r : block.residents)
            names += (names.empty() ? "'" : ", '") + desc.resources[r].name + "'";
        throw GraphError("render graph: a memory block of " + mib(block.size) + " for " + names +
                         " exceeds the device's largest allocation (" + mib(limits.maxMemoryAllocationSize) +
                         ")");
    }
    if (plan.memory.bytesWithAliasing > limits.deviceLocalBytes)
        throw GraphError("render graph: transient resources need " + mib(plan.memory.bytesWithAliasing) +
                         ", more than the device's " + mib(limits.deviceLocalBytes) +
                         " of device-local memory");
}

} // namespace glint::graph
