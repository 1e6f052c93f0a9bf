cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

option(GLINT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GLINT_BUILD_SAMPLES "Build the sample applications" ON)
option(GLINT_BUILD_TOOLS "Build benchmarks and helper tools" ON)
option(GLINT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Vulkan 1.3 REQUIRED)
find_package(fmt REQUIRED)
find_package(glm REQUIRED)
find_package(spdlog REQUIRED)
find_package(TinyGLTF REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Every glint target gets the same warnings; they must stay clean.
add_library(glint_warnings INTERFACE)
target_compile_options(glint_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
  # `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` zero-fills the rest on purpose: the idiomatic Vulkan form.
  -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 at -O3 reports -Wrestrict inside libstdc++'s string concatenation (GCC bug 105329).
  target_compile_options(glint_warnings INTERFACE -Wno-restrict)
endif()
if(GLINT_WARNINGS_AS_ERRORS)
  target_compile_options(glint_warnings INTERFACE -Werror)
endif()
# Exported only because static glint libraries name it as a (compile-only) private dependency.
set_target_properties(glint_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS glint_warnings EXPORT glintTargets)

include(cmake/GlintShaders.cmake)
include(cmake/GlintPublicHeaders.cmake)
include(cmake/GlintTesting.cmake) # GLINT_TEST_ENV and how tests get it

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(passes)
include(cmake/GlintPackage.cmake)

if(GLINT_BUILD_TESTS)
  enable_testing() # before samples/ and tools/, which add tests of their own
endif()
if(GLINT_BUILD_SAMPLES OR GLINT_BUILD_TOOLS OR GLINT_BUILD_TESTS)
  add_subdirectory(tools/cli) # command-line parsing shared by samples and tools
endif()
if(GLINT_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(GLINT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(GLINT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(tests/fuzz) # GLINT_BUILD_FUZZERS (clang): libFuzzer targets and their smoke tests
