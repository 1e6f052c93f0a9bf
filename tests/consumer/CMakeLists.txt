# A program that uses glint the way another project would: find_package(glint) against an
# install prefix, or add_subdirectory(glint) when GLINT_SOURCE_DIR is given. It includes
# only <glint/...> headers and links glint::passes.
cmake_minimum_required(VERSION 3.25)
project(glint_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(GLINT_SOURCE_DIR)
  set(GLINT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(GLINT_BUILD_SAMPLES OFF CACHE BOOL "" FORCE)
  set(GLINT_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
  add_subdirectory("${GLINT_SOURCE_DIR}" glint EXCLUDE_FROM_ALL)
else()
  find_package(glint 0.1 REQUIRED)
endif()

# Uses glint's passes only (Hi-Z on its own depth image).
add_executable(glint-consumer consumer_hiz.cpp consumer_check.cpp)
target_link_libraries(glint-consumer PRIVATE glint::passes)

# Embeds a shader of its own: glint's passes must still find theirs.
glint_add_shader_library(consumer_shaders SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/gradient.comp")
add_executable(glint-consumer-shaders consumer_own_shader.cpp consumer_check.cpp)
target_link_libraries(glint-consumer-shaders PRIVATE glint::passes consumer_shaders)
