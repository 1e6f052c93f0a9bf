#include "gpu_test.h"

#include "glint_test_shaders_shaders.h"
#include "gpu/shader_library.h"

#include <memory>

namespace glint::testing {
namespace {

std::unique_ptr<gpu::Context>& sharedContext() {
    static std::unique_ptr<gpu::Context> context;
    return context;
}

// Destroys the shared context before static destruction, while spdlog still exists.
class ContextEnvironment : public ::testing::Environment {
public:
    void TearDown() override { sharedContext().reset(); }
};
const auto* kEnvironment = ::testing::AddGlobalTestEnvironment(new ContextEnvironment);

} // namespace

std::span<const uint32_t> testShader(std::string_view name) {
    static const gpu::ShaderLibrary library("glint_test_shaders", embedded::glint_test_shaders());
    return library.find(name);
}

gpu::Context& GpuTest::context() {
    auto& ctx = sharedContext();
    if (!ctx) {
        gpu::ContextOptions options;
        options.validation = true;
        options.requireValidationLayer = true;
        ctx = std::make_unique<gpu::Context>(options);
    }
    return *ctx;
}

void GpuTest::SetUp() {
    context().validationLog().clear();
}

void GpuTest::TearDown() {
    const auto problems = context().validationLog().takeProblems();
    if (!problems.empty())
        ADD_FAILURE() << "Vulkan validation reported " << problems.size() << " message(s):\n"
                      << gpu::formatMessages(problems);
}

std::vector<gpu::ValidationMessage> GpuTest::takeValidationMessages() {
    return context().validationLog().takeProblems();
}

void GpuTest::provokeValidationError() {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0; // invalid: VUID-VkBufferCreateInfo-size-00912
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    vkCreateBuffer(context().device(), &info, nullptr, &buffer);
    if (buffer) // a driver may still create it
        vkDestroyBuffer(context().device(), buffer, nullptr);
}

bool containsMessage(const std::vector<gpu::ValidationMessage>& messages, const std::string& needle) {
    for (const auto& m : messages)
        if (m.id.find(needle) != std::string::npos || m.text.find(needle) != std::string::npos)
            return true;
    return false;
}

} // namespace glint::testing
