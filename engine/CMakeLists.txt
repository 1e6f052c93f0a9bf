find_library(GLINT_STB_LIBRARY stb REQUIRED)

add_library(glint_engine
  core/log.cpp
  gpu/buffer.cpp
  gpu/context.cpp
  gpu/debug_name.cpp
  gpu/device_selection.cpp
  gpu/format.cpp
  gpu/gpu_timer.cpp
  gpu/image.cpp
  gpu/memory.cpp
  gpu/pipeline.cpp
  gpu/readback.cpp
  gpu/shader_library.cpp
  gpu/validation_log.cpp
  gpu/vk_check.cpp
  io/image_convert.cpp
  io/png.cpp
)
add_library(glint::engine ALIAS glint_engine)
target_include_directories(glint_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_engine
  PUBLIC Vulkan::Vulkan glm::glm spdlog::spdlog
  PRIVATE glint_warnings glint_shaders ${GLINT_STB_LIBRARY})
