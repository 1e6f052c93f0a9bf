find_package(GTest REQUIRED)
include(GoogleTest)

# Tests always run on lavapipe, with the Khronos layer and synchronization validation on.
set(GLINT_LAVAPIPE_ICD "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE FILEPATH "lavapipe ICD for tests")
set(GLINT_TEST_ENV
  "VK_DRIVER_FILES=${GLINT_LAVAPIPE_ICD}"
  "VK_ICD_FILENAMES=${GLINT_LAVAPIPE_ICD}"
  "GLINT_VALIDATION=1"
  "LP_NUM_THREADS=2")

add_library(glint_test_support STATIC support/gpu_test.cpp)
target_include_directories(glint_test_support PUBLIC support)
target_link_libraries(glint_test_support PUBLIC glint::engine GTest::gtest PRIVATE glint_warnings)

# Unit tests: no GPU, no Vulkan calls.
file(GLOB glint_unit_tests CONFIGURE_DEPENDS unit/*.cpp)
add_executable(glint_unit_tests ${glint_unit_tests})
target_link_libraries(glint_unit_tests PRIVATE glint::engine GTest::gtest_main glint_warnings)
gtest_discover_tests(glint_unit_tests DISCOVERY_TIMEOUT 60)

# Graph compiler tests: plain data in, plan out, no GPU.
file(GLOB glint_graph_tests CONFIGURE_DEPENDS graph/*.cpp)
add_executable(glint_graph_tests ${glint_graph_tests})
target_compile_definitions(glint_graph_tests PRIVATE GLINT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
find_package(nlohmann_json REQUIRED)
target_link_libraries(glint_graph_tests PRIVATE glint::engine GTest::gtest_main nlohmann_json::nlohmann_json glint_warnings)
gtest_discover_tests(glint_graph_tests DISCOVERY_TIMEOUT 60)

# GPU tests on lavapipe.
file(GLOB glint_gpu_tests CONFIGURE_DEPENDS gpu/*.cpp)
add_executable(glint_gpu_tests ${glint_gpu_tests})
target_link_libraries(glint_gpu_tests PRIVATE glint_test_support GTest::gtest_main glint_warnings)
gtest_discover_tests(glint_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${GLINT_TEST_ENV}" TIMEOUT 300)
