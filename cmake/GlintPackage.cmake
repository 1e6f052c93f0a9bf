# `cmake --install` makes a CMake package: find_package(glint) gives glint::engine and
# glint::passes (static), their public headers under include/glint/, and
# glint_add_shader_library() for the consumer's own shaders.
include(CMakePackageConfigHelpers)
set(GLINT_CMAKE_INSTALL_DIR "lib/cmake/glint")
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION "${GLINT_CMAKE_INSTALL_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/glintConfig.cmake" INSTALL_DESTINATION "${GLINT_CMAKE_INSTALL_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/glintConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/glintConfig.cmake" "${PROJECT_BINARY_DIR}/glintConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/GlintShaders.cmake" DESTINATION "${GLINT_CMAKE_INSTALL_DIR}")
