# Public headers under a glint/ prefix without moving the sources.
#
#   glint_public_headers(<target> BASE_DIR <dir> HEADERS <relative path>...)
#
# Each header is copied (at configure time; editing one re-runs CMake) to
# <build>/include/glint/<relative path>, its quoted includes of glint's own folders
# rewritten to <glint/...>. The target gets that folder as its public include directory
# in the build tree, `include` once installed, and `cmake --install` installs exactly
# these headers: internal ones stay out of the consumer's include path.
set(GLINT_HEADER_FOLDERS "core|gpu|graph|io|scene|common|composite|forward|gbuffer|hiz|lighting|normal_mask|ssr|vignette")
set(GLINT_PUBLIC_INCLUDE_DIR "${PROJECT_BINARY_DIR}/include")

function(glint_public_headers target)
  cmake_parse_arguments(ARG "" "BASE_DIR" "HEADERS" ${ARGN})
  foreach(header IN LISTS ARG_HEADERS)
    set(src "${ARG_BASE_DIR}/${header}")
    set(dst "${GLINT_PUBLIC_INCLUDE_DIR}/glint/${header}")
    file(READ "${src}" text)
    string(REGEX REPLACE "#include \"((${GLINT_HEADER_FOLDERS})/[^\"]+)\"" "#include <glint/\\1>" text "${text}")
    file(CONFIGURE OUTPUT "${dst}" CONTENT "${text}" @ONLY)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${src}")
    get_filename_component(dir "${header}" DIRECTORY)
    install(FILES "${dst}" DESTINATION "include/glint/${dir}")
  endforeach()
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${GLINT_PUBLIC_INCLUDE_DIR}>" "$<INSTALL_INTERFACE:include>")
endfunction()
