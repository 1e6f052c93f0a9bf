# libFuzzer targets. Configure with clang and -DGLINT_BUILD_FUZZERS=ON (the `asan` preset does);
# each target gets a CTest that runs a fixed number of inputs from its seed corpus, and
# scripts/fuzz-long.sh runs them for as long as you like. See docs/SECURITY.md.
option(GLINT_BUILD_FUZZERS "Build the libFuzzer targets (clang only) and their smoke tests" OFF)
if(NOT GLINT_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GLINT_BUILD_FUZZERS needs clang (libFuzzer); this build uses ${CMAKE_CXX_COMPILER_ID}. "
                      "Configure with CC=clang-14 CXX=clang++-14 or the asan preset.")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
enable_testing()

set(GLINT_FUZZ_SANITIZERS "address,undefined")
set(GLINT_FUZZ_SMOKE_RUNS 2000 CACHE STRING "Inputs each fuzz smoke test runs")
# The engine is instrumented too (coverage + sanitizers), so the fuzzers see inside the loader and
# the graph; anything else linking it in this build gets the sanitizer runtimes.
target_compile_options(glint_engine PRIVATE -fsanitize=fuzzer-no-link,${GLINT_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
target_link_options(glint_engine INTERFACE -fsanitize=${GLINT_FUZZ_SANITIZERS})

# Seed corpora, generated from tests/fuzz/make_seeds.py into the build tree (nothing large is committed).
set(GLINT_FUZZ_CORPUS_DIR "${CMAKE_CURRENT_BINARY_DIR}/corpus")
add_custom_command(
  OUTPUT "${GLINT_FUZZ_CORPUS_DIR}/.stamp"
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py" "${GLINT_FUZZ_CORPUS_DIR}"
  COMMAND ${CMAKE_COMMAND} -E touch "${GLINT_FUZZ_CORPUS_DIR}/.stamp"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py"
  COMMENT "Generating fuzz seed corpora")
add_custom_target(glint_fuzz_seeds DEPENDS "${GLINT_FUZZ_CORPUS_DIR}/.stamp")

# glint_add_fuzzer(<name> <sources>...): a libFuzzer executable linked against the engine.
# Seeds: corpus/<name>/ (from make_seeds.py when it writes that folder, else the source folder
# tests/fuzz/corpus/<name>/ if any); dictionary: tests/fuzz/<name>.dict if present.
function(glint_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${GLINT_FUZZ_SANITIZERS} -fno-omit-frame-pointer
                                         -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${GLINT_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE glint::engine glint_warnings)
  add_dependencies(${name} glint_fuzz_seeds)

  set(corpus "${GLINT_FUZZ_CORPUS_DIR}/${name}")
  set(args -runs=${GLINT_FUZZ_SMOKE_RUNS} -seed=1 -timeout=10 -rss_limit_mb=2048 -max_len=65536)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict")
    list(APPEND args "-dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict")
  endif()
  set(seed_dirs "${corpus}")
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    list(APPEND seed_dirs "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif()
  # New inputs go to a scratch folder, so the smoke run is the same every time. The generated
  # corpus folder is created if make_seeds.py writes none for this target (libFuzzer stops on
  # a missing folder).
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/smoke-${name}")
  list(JOIN args " " args_text)
  list(JOIN seed_dirs " " seeds_text)
  add_test(NAME fuzz_${name}_smoke
           COMMAND sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' '${corpus}' && exec '$<TARGET_FILE:${name}>' ${args_text} '${scratch}' ${seeds_text}")
  set_tests_properties(fuzz_${name}_smoke PROPERTIES TIMEOUT 600 LABELS fuzz)
endfunction()

glint_add_fuzzer(fuzz_gltf_text fuzz_gltf_text.cpp fuzz_gltf_common.cpp)
glint_add_fuzzer(fuzz_gltf_binary fuzz_gltf_binary.cpp fuzz_gltf_common.cpp)
glint_add_fuzzer(fuzz_graph graph_fuzzer.cpp) # render-graph declaration + compile (issue 15); byte format: README.md
glint_add_fuzzer(fuzz_hdr fuzz_hdr.cpp) # the .hdr environment decoder behind --environment

glint_pin_test_environment() # GLINT_TEST_ENV on every test above
