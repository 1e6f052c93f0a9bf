#pragma once
// The validation guard. Every GPU test derives from GpuTest: one lavapipe context with
// the Khronos layer and synchronization validation is shared by the test binary, and a
// test fails if the layer reported any warning or error while it ran, with the text.
#include "gpu/context.h"

#include <gtest/gtest.h>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint::testing {

class GpuTest : public ::testing::Test {
protected:
    static gpu::Context& context();

    void SetUp() override;
    void TearDown() override;

    // For tests that provoke a message on purpose: takes what the layer said so far, so
    // the guard does not fail the test for it.
    std::vector<gpu::ValidationMessage> takeValidationMessages();

    // Makes one invalid API call (vkCreateBuffer of size 0), so the layer reports
    // kProvokedValidationError: for tests of what happens after a validation error.
    void provokeValidationError();
};

inline constexpr const char* kProvokedValidationError = "VUID-VkBufferCreateInfo-size-00912";

// SPIR-V of a test-only shader (tests/shaders, its own library glint_test_shaders).
std::span<const uint32_t> testShader(std::string_view name);

bool containsMessage(const std::vector<gpu::ValidationMessage>& messages, const std::string& needle);

} // namespace glint::testing
