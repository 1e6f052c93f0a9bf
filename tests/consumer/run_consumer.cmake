# Builds and runs tests/consumer as another project would, then checks what it printed.
#   cmake -DMODE=installed|subdir -DGLINT_BUILD_DIR=... -DGLINT_SOURCE_DIR=... -DWORK_DIR=...
#         -DGENERATOR=... [-DLAUNCHER=ccache] -P run_consumer.cmake
# installed: `cmake --install` glint's build tree into WORK_DIR/prefix, find_package(glint).
# subdir:    add_subdirectory(glint) from the source tree (builds glint's libraries again).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

set(consumer_args -S "${GLINT_SOURCE_DIR}/tests/consumer" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release)
if(LAUNCHER)
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(MODE STREQUAL "installed")
  file(REMOVE_RECURSE "${WORK_DIR}/prefix")
  run(${CMAKE_COMMAND} --install "${GLINT_BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
  # Internal headers must not be installed, public ones only under glint/.
  foreach(internal gpu/vk_check.h graph/compile_phases.h graph/access_info.h)
    if(EXISTS "${WORK_DIR}/prefix/include/glint/${internal}")
      message(FATAL_ERROR "internal header ${internal} was installed")
    endif()
  endforeach()
  if(EXISTS "${WORK_DIR}/prefix/include/gpu")
    message(FATAL_ERROR "headers installed outside include/glint/")
  endif()
  run(${CMAKE_COMMAND} ${consumer_args} "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
elseif(MODE STREQUAL "subdir")
  run(${CMAKE_COMMAND} ${consumer_args} "-DGLINT_SOURCE_DIR=${GLINT_SOURCE_DIR}")
else()
  message(FATAL_ERROR "MODE must be installed or subdir")
endif()
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build" --target glint-consumer glint-consumer-shaders)
run("${WORK_DIR}/build/glint-consumer")
run("${WORK_DIR}/build/glint-consumer-shaders")
