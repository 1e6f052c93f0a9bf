find_library(GLINT_STB_LIBRARY stb REQUIRED)
find_package(nlohmann_json REQUIRED)
# SPIR-V reflection (gpu/shader_reflection.cpp): SPIRV-Cross's C API, Debian 12's
# libspirv-cross-c-shared-dev. The full path keeps the installed package's link line
# self-contained (no find_dependency for it in glintConfig.cmake).
find_path(GLINT_SPIRV_CROSS_INCLUDE_DIR spirv_cross_c.h PATH_SUFFIXES spirv_cross)
find_library(GLINT_SPIRV_CROSS_LIBRARY spirv-cross-c-shared)
if(NOT GLINT_SPIRV_CROSS_INCLUDE_DIR OR NOT GLINT_SPIRV_CROSS_LIBRARY)
  message(FATAL_ERROR "glint needs SPIRV-Cross's C API for shader reflection: on Debian/Ubuntu "
                      "apt-get install libspirv-cross-c-shared-dev (scripts/install-deps.sh does)")
endif()

add_library(glint_engine
  core/log.cpp
  gpu/barrier.cpp
  gpu/buffer.cpp
  gpu/context.cpp
  gpu/debug_name.cpp
  gpu/device_selection.cpp
  gpu/format.cpp
  gpu/host_device.cpp
  gpu/host_context.cpp
  gpu/gpu_timer.cpp
  gpu/image.cpp
  gpu/memory.cpp
  gpu/pipeline.cpp
  gpu/readback.cpp
  gpu/shader_library.cpp
  gpu/shader_reflection.cpp
  gpu/validation_log.cpp
  gpu/vk_check.cpp
  graph/detail/access_info.cpp
  graph/blackboard.cpp
  graph/detail/compile_barriers.cpp
  graph/detail/compile_barrier_alias.cpp
  graph/detail/compile_barrier_boundary.cpp
  graph/detail/compile_barrier_single_use.cpp
  graph/detail/compile_cull_order.cpp
  graph/detail/compile_edges.cpp
  graph/detail/compile_lifetimes.cpp
  graph/detail/compile_memory.cpp
  graph/detail/plan_snapshot.cpp
  graph/detail/compile_cycles.cpp
  graph/detail/compile_validate.cpp
  graph/detail/compile_resources.cpp
  graph/detail/compile_validate_errors.cpp
  graph/detail/compile_content.cpp
  graph/detail/compile_declarations.cpp
  graph/compiler.cpp
  graph/detail/declaration_checks.cpp
  graph/executor.cpp
  graph/detail/executor_checks.cpp
  graph/frame_slot.cpp
  graph/pass_bindings.cpp
  graph/graph_export.cpp
  graph/pass_context.cpp
  graph/pass_callables.cpp
  graph/render_graph.cpp
  graph/render_graph_import.cpp
  graph/render_graph_resources.cpp
  graph/detail/vk_names.cpp
  io/flip.cpp
  io/float_image.cpp
  io/image_compare.cpp
  io/hdr_image.cpp
  io/image_convert.cpp
  io/png.cpp
  scene/builtin_scenes.cpp
  scene/frame_uniforms.cpp
  scene/gltf_accessors.cpp
  scene/gltf_container.cpp
  scene/gltf_files.cpp
  scene/gltf_images.cpp
  scene/gltf_loader.cpp
  scene/gltf_schema.cpp
  scene/mesh_builders.cpp
  scene/scene.cpp
  scene/scene_gpu.cpp
)
add_library(glint::engine ALIAS glint_engine)
# glint's own code (and its tests, samples and tools) includes "gpu/context.h"; consumers
# include <glint/gpu/context.h> from the public header copies. graph/detail/ holds the
# compiler's phases and the executor's internal checks: none of it is in the list below,
# so it is never installed and a consumer cannot come to depend on it.
target_include_directories(glint_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
glint_public_headers(glint_engine BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR} HEADERS
  core/error.h core/log.h
  gpu/barrier.h gpu/buffer.h gpu/context.h gpu/format.h gpu/gpu_timer.h gpu/host_device.h gpu/image.h gpu/memory.h
  gpu/pipeline.h gpu/readback.h gpu/shader_library.h gpu/shader_reflection.h gpu/validation_log.h
  graph/blackboard.h graph/compiled_graph.h graph/compiler.h graph/executor.h graph/frame_slot.h graph/graph_desc.h
  graph/graph_export.h graph/graph_types.h graph/pass_bindings.h graph/pass_callables.h graph/pass_context.h
  graph/declared_names.h graph/render_graph.h graph/render_graph_inline.h
  io/hdr_image.h io/image_convert.h io/png.h
  scene/builtin_scenes.h scene/frame_uniforms.h scene/gltf_loader.h scene/mesh_builders.h scene/scene.h
  scene/scene_gpu.h)
set_target_properties(glint_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(glint_engine
  PUBLIC Vulkan::Vulkan glm::glm spdlog::spdlog TinyGLTF::TinyGLTF
  PRIVATE glint_warnings glint_shaders nlohmann_json::nlohmann_json ${GLINT_STB_LIBRARY}
          ${GLINT_SPIRV_CROSS_LIBRARY})
target_include_directories(glint_engine PRIVATE ${GLINT_SPIRV_CROSS_INCLUDE_DIR})
install(TARGETS glint_engine EXPORT glintTargets ARCHIVE DESTINATION lib)
