# glint-host: a plain-Vulkan renderer that inserts glint's Hi-Z + SSR + composite into
# its own frame. Its shaders are its own, embedded in a registry of its own
# (glint_host_shaders); they include glint's shading model (shaders/include) so the host
# shades what glint-forward shades.
glint_add_shader_library(glint_host_shaders
  INCLUDE_DIR "${PROJECT_SOURCE_DIR}/shaders/include"
  SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_scene.vert" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_forward.frag"
          "${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_fullscreen.vert" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_sky.frag")

add_executable(glint-host
  main.cpp host_options.cpp host_app.cpp host_vulkan.cpp host_resources.cpp host_scene.cpp host_pipelines.cpp
  host_targets.cpp host_forward.cpp host_frames.cpp glint_post.cpp)
target_link_libraries(glint-host PRIVATE glint_sample_common glint_host_shaders glint_warnings)

# CI: glint-host on lavapipe with validation + synchronization validation, compared with
# glint-forward (same tracer, camera, size and frame count). Tolerances: with D32 depth
# the host hands SSR the same colour, depth, normal and specular values glint-forward's
# passes make (same shading code, same vertex math, `precise` positions), so the images
# must be bit-identical (0/255, no pixel may differ); with D24S8 depth SSR traces 24-bit
# quantized depth, which can move a hit by a texel, so the project's image tolerance
# applies (5/255 per channel on at most 0.1 % of the pixels; measured: 1 pixel off by 1).
# Reversed-Z renders through a flipped projection, whose float rounding differs (SSR gets
# the standard depth back from glint's conversion), so it also gets the project's image
# tolerance (measured with hiz: 105 pixels differ, 1 of them by more than 5/255: 7).
if(GLINT_BUILD_TESTS AND GLINT_BUILD_TOOLS)
  set(host_test_dir "${CMAKE_CURRENT_BINARY_DIR}/test-output")
  set(host_test_script "${CMAKE_CURRENT_SOURCE_DIR}/run_host_test.sh")
  set(host_compare ${host_test_script} matches-forward $<TARGET_FILE:glint-host> $<TARGET_FILE:glint-forward>
                   $<TARGET_FILE:glint-imgdiff>)
  add_test(NAME host_matches_forward_d32 COMMAND ${host_compare} ${host_test_dir}/d32 0 0)
  add_test(NAME host_matches_forward_hiz_camera
           COMMAND ${host_compare} ${host_test_dir}/hiz-camera 0 0 --ssr hiz --camera 6,3,9:0,1,0)
  add_test(NAME host_matches_forward_d24s8 COMMAND ${host_compare} ${host_test_dir}/d24s8 5 0.001 --depth d24s8)
  add_test(NAME host_matches_forward_reversed_z_hiz
           COMMAND ${host_compare} ${host_test_dir}/reversed-z-hiz 5 0.001 --reversed-z --ssr hiz)
  add_test(NAME host_validation_warnings_exit_3
           COMMAND ${host_test_script} validation-exit $<TARGET_FILE:glint-host> ${host_test_dir}/validation-exit)
  set_tests_properties(host_matches_forward_d32 host_matches_forward_hiz_camera host_matches_forward_d24s8
                       host_matches_forward_reversed_z_hiz
                       host_validation_warnings_exit_3 PROPERTIES TIMEOUT 120)
endif()

glint_pin_test_environment() # GLINT_TEST_ENV on every test above
