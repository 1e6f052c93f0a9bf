# The environment every glint test runs in, and the two ways tests get it.
#
# Every test runs on lavapipe (VK_DRIVER_FILES, and VK_ICD_FILENAMES for older loaders, pinned
# to its ICD so another driver on the machine cannot answer), with the Khronos layer and
# synchronization validation on (GLINT_VALIDATION=1: what the samples and tools read; the GPU
# tests' shared context turns it on itself) and lavapipe's threads limited to the 2 cores CI has.
# tests/check_test_environment.py (CTest `test_environment_pinned`) checks that every registered
# test gets all of it; tests/gpu/test_environment_test.cpp checks that a test process sees it.
set(GLINT_LAVAPIPE_ICD "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE FILEPATH "lavapipe ICD for tests")
set(GLINT_TEST_ENV
  "VK_DRIVER_FILES=${GLINT_LAVAPIPE_ICD}"
  "VK_ICD_FILENAMES=${GLINT_LAVAPIPE_ICD}"
  "GLINT_VALIDATION=1"
  "LP_NUM_THREADS=2")

include(GoogleTest)

# glint_discover_tests(<target> [TIMEOUT <seconds>]): gtest_discover_tests with GLINT_TEST_ENV on
# every discovered test. Not `PROPERTIES ENVIRONMENT "${GLINT_TEST_ENV}"`: CMake's discovery
# script (3.25) expands the property values into separate arguments, so each test got only the
# list's first item and the pairs after it shifted (TIMEOUT was lost too); escaping the
# semicolons does not survive its two expansions. Instead a CTest include file, read after the
# discovery's own, sets the whole list on the names the discovery found.
function(glint_discover_tests target)
  cmake_parse_arguments(D "" "TIMEOUT" "" ${ARGN})
  set(properties "")
  if(D_TIMEOUT)
    set(properties PROPERTIES TIMEOUT ${D_TIMEOUT})
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${properties})
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${target}_environment.cmake")
  file(WRITE "${script}"
       "set_tests_properties(\${${target}_TESTS} PROPERTIES ENVIRONMENT [==[${GLINT_TEST_ENV}]==])\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

# glint_pin_test_environment(): call at the end of a CMakeLists.txt that adds tests with
# add_test. Puts GLINT_TEST_ENV in front of each test's own ENVIRONMENT, so a test that needs
# more (VK_LOADER_DEBUG, VK_LAYER_PATH) keeps it and an entry of its own wins over the base.
function(glint_pin_test_environment)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} ENVIRONMENT own)
    if(own)
      set_tests_properties(${test} PROPERTIES ENVIRONMENT "${GLINT_TEST_ENV};${own}")
    else()
      set_tests_properties(${test} PROPERTIES ENVIRONMENT "${GLINT_TEST_ENV}")
    endif()
  endforeach()
endfunction()
