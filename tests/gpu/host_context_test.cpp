// A Context over a host renderer's own device: the requirement check names what is
// missing, and a graph runs on the host's device with raw VkImage/VkBuffer imports. The
// host devices live on the shared test instance, so its validation messenger (sync
// validation on) watches them too.
#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/readback.h"
#include "gpu/vk_check.h"
#include "gpu_test.h"
#include "graph/executor.h"

using glint::testing::GpuTest;
using namespace glint;
using namespace glint::graph;

namespace {

// A device the "host" creates itself, with whatever it chose to enable.
struct HostOwnedDevice {
    HostOwnedDevice(gpu::Context& shared, bool everythingGlintNeeds) {
        features13.dynamicRendering = features13.synchronization2 = features13.maintenance4 =
            everythingGlintNeeds ? VK_TRUE : VK_FALSE;
        if (everythingGlintNeeds)
            extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queue.queueFamilyIndex = shared.queueFamily();
        queue.queueCount = 1;
        queue.pQueuePriorities = &priority;
        VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features13};
        info.queueCreateInfoCount = 1;
        info.pQueueCreateInfos = &queue;
        info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
        info.ppEnabledExtensionNames = extensions.data();
        gpu::check(vkCreateDevice(shared.physicalDevice(), &info, nullptr, &device), "vkCreateDevice");
        host.instance = shared.instance();
        host.physicalDevice = shared.physicalDevice();
        host.device = device;
        host.queueFamily = shared.queueFamily();
        host.instanceApiVersion = VK_API_VERSION_1_3;
        host.enabledFeatures = &features13;
        host.enabledExtensions.assign(extensions.begin(), extensions.end());
    }
    ~HostOwnedDevice() { vkDestroyDevice(device, nullptr); }
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    std::vector<const char*> extensions;
    VkDevice device = VK_NULL_HANDLE;
    gpu::HostDevice host;
};

} // namespace

TEST_F(GpuTest, HostContextNamesEachMissingFeatureAndExtension) {
    HostOwnedDevice bare(context(), false);
    try {
        gpu::Context host(bare.host);
        FAIL() << "a device without glint's features must be rejected";
    } catch (const Error& e) {
        const std::string text = e.what();
        for (const char* name :
             {"dynamicRendering", "synchronization2", "maintenance4", "VK_KHR_push_descriptor"})
            EXPECT_NE(text.find(name), std::string::npos) << name << " not named in: " << text;
    }
}

TEST_F(GpuTest, GraphRunsOnHostDeviceWithRawImageAndBufferImports) {
    HostOwnedDevice owned(context(), true);
    {
        gpu::Context host(owned.host);
        EXPECT_FALSE(host.ownsDevice());
        EXPECT_EQ(host.device(), owned.device);
        constexpr uint32_t w = 24, h = 16;
        // The host's own image and buffer; glint sees only their raw handles.
        gpu::Image hostImage(host, {"host-image", VK_FORMAT_R8G8B8A8_UNORM, w, h, 1, 1,
                                    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
        gpu::Buffer hostBuffer(host, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback);
        gpu::ComputePipeline pattern(host, glint::testing::testShader("test_pattern.comp"));

        ExternalImage image;
        image.image = hostImage.handle();
        image.view = hostImage.view();
        image.format = VK_FORMAT_R8G8B8A8_UNORM;
        image.extent = {w, h};
        image.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        ExternalBuffer buffer{hostBuffer.handle(), 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT};

        RenderGraph g({w, h});
        auto out = g.importTexture("host-image", image, ImportedState::leftForTransferRead());
        auto marks = g.importBuffer("host-buffer", buffer, ImportedState::readByHost());
        g.addPass(
            "pattern", PassKind::Compute, [&](PassBuilder& b) { out = b.writeStorage(out); },
            [&, out](PassContext& pc) {
                const uint32_t params[3] = {w, h, 9};
                pc.bindPipeline(pattern).bind("outImage", out).pushConstants(params).commit();
                vkCmdDispatch(pc.cmd(), (w + 7) / 8, (h + 7) / 8, 1);
            });
        g.addPass(
            "mark", PassKind::Transfer, [&](PassBuilder& b) { marks = b.write(marks, Access::TransferDst); },
            [marks](PassContext& pc) { vkCmdFillBuffer(pc.cmd(), pc.buffer(marks), 0, 256, 0xA5A5A5A5u); });
        GraphExecutor executor(host);
        executor.execute(g);

        const auto pixels =
            gpu::readImage(host, hostImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        std::size_t wrong = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                wrong += pixels.texel<uint8_t>(x, y)[0] != uint8_t((x * 7 + 9) & 255) ||
                         pixels.texel<uint8_t>(x, y)[1] != uint8_t((y * 13) & 255);
        EXPECT_EQ(wrong, 0u);
        const auto* words = static_cast<const uint32_t*>(hostBuffer.mapped());
        EXPECT_EQ(words[0], 0xA5A5A5A5u);
        EXPECT_EQ(words[63], 0xA5A5A5A5u);
    }
}

TEST_F(GpuTest, ExternalImportRejectsMissingHandlesByName) {
    RenderGraph g({8, 8});
    ExternalImage image; // no handles
    try {
        g.importTexture("host-color", image, {});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'host-color'"), std::string::npos);
    }
    EXPECT_THROW(g.importBuffer("host-buffer", ExternalBuffer{}, {}), Error);
}
