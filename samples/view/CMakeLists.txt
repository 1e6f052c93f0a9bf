# glint-view. Debian's libimgui-dev ships Dear ImGui 1.86 with its backends compiled into
# libimgui.a; the GLFW backend is used from there. Its Vulkan backend needs a VkRenderPass,
# which glint's dynamic-rendering graph passes do not have, so the ImGui draw is a graph
# pass of the viewer's own (imgui_pass.cpp, shaders/imgui.*).
glint_add_shader_library(glint_view_shaders SOURCES
  "${CMAKE_CURRENT_SOURCE_DIR}/shaders/imgui.vert" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/imgui.frag")

# The parts without a window or device (unit-tested in tests/view_unit_test.cpp).
add_library(glint_view_core STATIC view_options.cpp camera.cpp scripted_run.cpp swapchain_choice.cpp)
target_include_directories(glint_view_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(glint_view_core PUBLIC glint::engine glint::passes glint_cli PRIVATE glint_warnings)

add_executable(glint-view
  main.cpp window.cpp vulkan_device.cpp swapchain.cpp frame_sync.cpp present_passes.cpp
  imgui_pipeline.cpp imgui_pass.cpp panel.cpp view_app.cpp)
target_include_directories(glint-view SYSTEM PRIVATE "${GLINT_IMGUI_INCLUDE_DIR}"
                                                     "${GLINT_IMGUI_INCLUDE_DIR}/backends")
target_link_libraries(glint-view PRIVATE glint_view_core glint_view_shaders "${GLINT_IMGUI_LIBRARY}" glfw
                                         glint_warnings)

if(GLINT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(glint_view_unit_tests tests/view_unit_test.cpp)
  target_link_libraries(glint_view_unit_tests PRIVATE glint_view_core GTest::gtest_main glint_warnings)
  add_test(NAME view_unit_tests COMMAND glint_view_unit_tests)
endif()

# CI: glint-view under Xvfb on lavapipe with validation + synchronization validation.
if(GLINT_BUILD_TESTS AND GLINT_BUILD_TOOLS)
  set(view_test_dir "${CMAKE_CURRENT_BINARY_DIR}/test-output")
  set(view_test_script "${CMAKE_CURRENT_SOURCE_DIR}/run_view_test.sh")
  add_test(NAME view_screenshot_matches_deferred
           COMMAND ${view_test_script} screenshot $<TARGET_FILE:glint-view> $<TARGET_FILE:glint-deferred>
                   $<TARGET_FILE:glint-imgdiff> ${view_test_dir}/screenshot)
  add_test(NAME view_switches_settings_and_resizes
           COMMAND ${view_test_script} interactive $<TARGET_FILE:glint-view> ${view_test_dir}/interactive)
  add_test(NAME view_without_display_points_to_headless_samples
           COMMAND ${view_test_script} no-display $<TARGET_FILE:glint-view> ${view_test_dir}/no-display)
  set_tests_properties(view_screenshot_matches_deferred view_switches_settings_and_resizes
                       view_without_display_points_to_headless_samples
                       PROPERTIES TIMEOUT 120)
endif()

glint_pin_test_environment() # GLINT_TEST_ENV on every test above
