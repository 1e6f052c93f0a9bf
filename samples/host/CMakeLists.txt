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
