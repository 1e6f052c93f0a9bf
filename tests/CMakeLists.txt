find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter) # the checks of the test environment and the docs

# Tests always run on lavapipe, with the Khronos layer and synchronization validation on:
# GLINT_TEST_ENV (cmake/GlintTesting.cmake), set on every test by glint_discover_tests and
# glint_pin_test_environment.

# Test-only shaders: a library of their own, never part of glint's.
file(GLOB glint_test_shader_sources CONFIGURE_DEPENDS shaders/*.comp shaders/*.frag)
glint_add_shader_library(glint_test_shaders INCLUDE_DIR "${PROJECT_SOURCE_DIR}/shaders/include"
  SOURCES ${glint_test_shader_sources})

add_library(glint_test_support STATIC support/gpu_test.cpp support/test_passes.cpp)
target_include_directories(glint_test_support PUBLIC support)
target_link_libraries(glint_test_support PUBLIC glint::engine GTest::gtest glint_test_shaders PRIVATE glint_warnings)

# Unit tests: no GPU, no Vulkan calls.
file(GLOB glint_unit_tests CONFIGURE_DEPENDS unit/*.cpp)
if(NOT TARGET glint_reference) # tools/reference (GLINT_BUILD_TOOLS)
  list(REMOVE_ITEM glint_unit_tests ${CMAKE_CURRENT_SOURCE_DIR}/unit/ggx_sampling_test.cpp)
endif()
add_executable(glint_unit_tests ${glint_unit_tests})
target_link_libraries(glint_unit_tests PRIVATE glint::engine GTest::gtest_main glint_warnings)
if(TARGET glint_reference)
  target_link_libraries(glint_unit_tests PRIVATE glint_reference)
endif()
if(TARGET glint-bench) # tools/bench (GLINT_BUILD_TOOLS): its configuration grid needs no GPU
  target_sources(glint_unit_tests PRIVATE tools/bench_grid_test.cpp ${PROJECT_SOURCE_DIR}/tools/bench/bench_grid.cpp)
  target_include_directories(glint_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
  target_link_libraries(glint_unit_tests PRIVATE glint::passes)
endif()
glint_discover_tests(glint_unit_tests)

# Graph compiler tests: plain data in, plan out, no GPU.
file(GLOB glint_graph_tests CONFIGURE_DEPENDS graph/*.cpp)
# The benchmark's synthetic frames (plain graph declarations) are compiled by the digest test too.
add_executable(glint_graph_tests ${glint_graph_tests} ${PROJECT_SOURCE_DIR}/tools/bench/synthetic_graph.cpp)
target_include_directories(glint_graph_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
target_compile_definitions(glint_graph_tests PRIVATE GLINT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
find_package(nlohmann_json REQUIRED)
target_link_libraries(glint_graph_tests PRIVATE glint::engine GTest::gtest_main nlohmann_json::nlohmann_json glint_warnings)
glint_discover_tests(glint_graph_tests)

# GPU tests on lavapipe.
file(GLOB glint_gpu_tests CONFIGURE_DEPENDS gpu/*.cpp)
add_executable(glint_gpu_tests ${glint_gpu_tests})
target_compile_definitions(glint_gpu_tests PRIVATE GLINT_LAVAPIPE_ICD="${GLINT_LAVAPIPE_ICD}")
target_link_libraries(glint_gpu_tests PRIVATE glint_test_support GTest::gtest_main glint_warnings)
if(TARGET glint_ceiling_probe) # tools/ceiling, built with GLINT_BUILD_TOOLS
  target_sources(glint_gpu_tests PRIVATE tools/ceiling_probe_test.cpp)
  target_link_libraries(glint_gpu_tests PRIVATE glint_ceiling_probe)
endif()
glint_discover_tests(glint_gpu_tests TIMEOUT 300)

# Image tests: both pipelines and glTF loading, on lavapipe with validation.
file(GLOB glint_image_tests CONFIGURE_DEPENDS image/*.cpp)
if(NOT TARGET glint_reference) # tools/reference (GLINT_BUILD_TOOLS): the ray-traced reference and its tests
  list(REMOVE_ITEM glint_image_tests ${CMAKE_CURRENT_SOURCE_DIR}/image/reference_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/image/reference_report_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/image/reference_environment_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/image/reference_comparison.cpp)
endif()
add_executable(glint_image_tests ${glint_image_tests})
target_compile_definitions(glint_image_tests PRIVATE
  GLINT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  GLINT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-output")
target_link_libraries(glint_image_tests PRIVATE glint_test_support glint::passes GTest::gtest_main glint_warnings)
if(TARGET glint_reference)
  target_link_libraries(glint_image_tests PRIVATE glint_reference)
endif()
glint_discover_tests(glint_image_tests TIMEOUT 300)

# Command-line tests of the samples and tools (exit codes, usage errors before any work).
add_subdirectory(cli)

# --camera x,y,z:tx,ty,tz: a placement renders; a malformed one is a usage error (exit 2) naming the option.
if(GLINT_BUILD_SAMPLES)
  add_test(NAME sample_renders_with_camera
           COMMAND glint-deferred --camera 3,1.5,6:0,0.8,0 --size 64x36 --out ${CMAKE_CURRENT_BINARY_DIR}/camera.png)
  set_tests_properties(sample_renders_with_camera PROPERTIES PASS_REGULAR_EXPRESSION "wrote ")
  # Glossy SSR on an orbiting camera, every glossy view, both pipelines (validation on: exit 3 on a message).
  foreach(sample deferred forward)
    foreach(view final raw accumulated confidence denoised)
      add_test(NAME sample_${sample}_glossy_${view}
               COMMAND glint-${sample} --glossy --camera-path orbit --frames 3 --view ${view} --compare --size 64x36
                       --out ${CMAKE_CURRENT_BINARY_DIR}/glossy_${sample}_${view}.png)
      set_tests_properties(sample_${sample}_glossy_${view} PROPERTIES PASS_REGULAR_EXPRESSION "ssr: linear-v2 glossy, view ${view}.*wrote ")
    endforeach()
  endforeach()
  foreach(camera "1,2:3,4,5" "1,1,1:1,1,1" "nan,0,0:0,0,1")
    string(MAKE_C_IDENTIFIER "${camera}" id)
    add_test(NAME sample_rejects_camera_${id}
             COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_REGEX=--camera: must be x,y,z:tx,ty,tz"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_usage_error.cmake -- $<TARGET_FILE:glint-forward>
                     --camera ${camera})
  endforeach()
endif()

# glint used by another project: against an install prefix made from this build tree, and
# through add_subdirectory; each consumer checks its own image (tests/consumer).
foreach(mode installed subdir)
  add_test(NAME consumer_${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DGLINT_BUILD_DIR=${PROJECT_BINARY_DIR}
                   -DGLINT_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode}
                   "-DGENERATOR=${CMAKE_GENERATOR}" "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 1500
    PASS_REGULAR_EXPRESSION "glint-consumer-shaders: gradient through glint's composite correct, validation clean")
endforeach()

# Every C++ source is clang-formatted (.clang-format); scripts/check-format.sh names the ones that are not.
find_program(GLINT_CLANG_FORMAT clang-format)
if(GLINT_CLANG_FORMAT)
  add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${GLINT_CLANG_FORMAT})
else()
  message(STATUS "format_check skipped: no clang-format (scripts/install-deps.sh installs it)")
endif()

# docs/PASSES.md's worked example quotes the vignette's shader, header and source whole; they must not drift apart.
add_test(NAME docs_passes_example_is_the_code
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_examples.py ${PROJECT_SOURCE_DIR}/docs/PASSES.md
                 ${PROJECT_SOURCE_DIR}/shaders/vignette.comp ${PROJECT_SOURCE_DIR}/passes/vignette/vignette_pass.h
                 ${PROJECT_SOURCE_DIR}/passes/vignette/vignette_pass.cpp)

# Every test above, in tests/cli, the samples' and the fuzzers' gets GLINT_TEST_ENV: this test
# lists them all and fails on any that does not (tests/check_test_environment.py says why).
add_test(NAME test_environment_pinned
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_test_environment.py ${CMAKE_CTEST_COMMAND}
                 ${PROJECT_BINARY_DIR} ${GLINT_TEST_ENV})
set_tests_properties(test_environment_pinned PROPERTIES PASS_REGULAR_EXPRESSION " 0 problem\\(s\\)")
glint_pin_test_environment()
