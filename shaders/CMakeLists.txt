# Every shader in this folder is compiled at build time and embedded in glint_shaders.
file(GLOB glint_shader_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.comp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.vert"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.frag")
glint_add_shader_library(glint_shaders
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include"
  SOURCES ${glint_shader_sources})
set_target_properties(glint_shaders PROPERTIES EXPORT_NAME shaders)
install(TARGETS glint_shaders EXPORT glintTargets ARCHIVE DESTINATION lib)
