# Command-line tests (issue 15): the shared parser and path checks, the exit-code
# mapping, and every usage-error class of glint-deferred, glint-forward, glint-host, glint-view,
# glint-bench, glint-ceiling, glint-imgdiff and glint-reference run as processes: exit 2, a message naming the option, and nothing from
# Vulkan before it: with VK_LOADER_DEBUG=info the loader prints "Found manifest file" as
# soon as glint asks for layers or creates an instance, and "Insert instance layer" when
# it creates one (cli_loader_marker_control proves a real run prints them; the loader's
# own "Vulkan Loader Version" line comes at library load and says nothing).

add_executable(glint_cli_tests number_parse_test.cpp command_line_test.cpp)
target_link_libraries(glint_cli_tests PRIVATE glint_cli GTest::gtest_main glint_warnings)
glint_discover_tests(glint_cli_tests)

add_executable(glint_cli_gpu_tests validation_exit_gpu_test.cpp)
target_link_libraries(glint_cli_gpu_tests PRIVATE glint_cli glint_test_support GTest::gtest_main glint_warnings)
glint_discover_tests(glint_cli_gpu_tests TIMEOUT 300)

set(glint_cli_out "${CMAKE_CURRENT_BINARY_DIR}/cli-output")
file(MAKE_DIRECTORY "${glint_cli_out}")
set(glint_cli_env "VK_LOADER_DEBUG=info") # on top of GLINT_TEST_ENV (glint_pin_test_environment)
set(glint_cli_no_vulkan "Found manifest file|Insert instance layer|device: ")

# glint_cli_usage_test(NAME name TARGET program EXPECT regex [NO_FILE path] ARGS ...)
function(glint_cli_usage_test)
  cmake_parse_arguments(T "" "NAME;TARGET;EXPECT;NO_FILE" "ARGS" ${ARGN})
  set(no_file "")
  if(T_NO_FILE)
    set(no_file "-DNO_FILE=${T_NO_FILE}")
  endif()
  add_test(NAME cli_${T_NAME}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_REGEX=${T_EXPECT}" "-DFORBID_REGEX=${glint_cli_no_vulkan}"
                   ${no_file} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:${T_TARGET}>
                   ${T_ARGS})
  set_tests_properties(cli_${T_NAME} PROPERTIES ENVIRONMENT "${glint_cli_env}" TIMEOUT 60)
endfunction()

if(GLINT_BUILD_SAMPLES OR GLINT_BUILD_TOOLS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME cli_make_sunset_hdr
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/make-environment.py ${glint_cli_out}/sunset.hdr 128)
  set_tests_properties(cli_make_sunset_hdr PROPERTIES FIXTURES_SETUP glint_sunset_hdr)
endif()

if(GLINT_BUILD_SAMPLES)
  add_test(NAME cli_loader_marker_control
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_REGEX=Found manifest file.*Insert instance layer.*device: " -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:glint-deferred> --size 32x18
                   --out ${glint_cli_out}/control.png)
  set_tests_properties(cli_loader_marker_control PROPERTIES ENVIRONMENT "${glint_cli_env}" TIMEOUT 120)

  # A scene file that exists but is not glTF is a scene error (exit 1) naming the file.
  add_test(NAME cli_deferred_bad_scene_file
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=glint-deferred: error: .*temple_deferred.png" -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:glint-deferred> --scene
                   ${PROJECT_SOURCE_DIR}/tests/golden/temple_deferred.png --size 32x18 --out ${glint_cli_out}/bad-scene.png)
  set_tests_properties(cli_deferred_bad_scene_file PROPERTIES TIMEOUT 120)

  foreach(sample deferred forward)
    set(p glint-${sample})
    set(png "${glint_cli_out}/${sample}-not-written.png")
    glint_cli_usage_test(NAME ${sample}_unknown_option TARGET ${p} EXPECT "usage error: .*--bogus" ARGS --bogus)
    glint_cli_usage_test(NAME ${sample}_missing_value TARGET ${p} EXPECT "usage error: --size" ARGS --size)
    glint_cli_usage_test(NAME ${sample}_size_overflow TARGET ${p} EXPECT "--size: '99999999999999999999x10' is out of range"
                         NO_FILE ${png} ARGS --size 99999999999999999999x10 --out ${png})
    glint_cli_usage_test(NAME ${sample}_size_zero TARGET ${p} EXPECT "--size: '0x10' is out of range" ARGS --size 0x10)
    glint_cli_usage_test(NAME ${sample}_size_garbage TARGET ${p} EXPECT "--size: '64x36abc' is not WxH"
                         ARGS --size 64x36abc)
    glint_cli_usage_test(NAME ${sample}_frames_not_integer TARGET ${p} EXPECT "--frames: '1e12' is not an integer"
                         ARGS --frames 1e12)
    glint_cli_usage_test(NAME ${sample}_frames_zero TARGET ${p} EXPECT "--frames: '0' is out of range" ARGS --frames 0)
    glint_cli_usage_test(NAME ${sample}_iterations_negative TARGET ${p} EXPECT "--max-iterations: '-5' is out of range"
                         ARGS --max-iterations -5)
    glint_cli_usage_test(NAME ${sample}_edge_fade_nan TARGET ${p} EXPECT "--edge-fade: 'nan' is not finite"
                         NO_FILE ${png} ARGS --edge-fade nan --out ${png})
    glint_cli_usage_test(NAME ${sample}_edge_fade_range TARGET ${p} EXPECT "--edge-fade: '0.6' is out of range"
                         ARGS --edge-fade 0.6)
    glint_cli_usage_test(NAME ${sample}_thickness_inf TARGET ${p} EXPECT "--thickness: 'inf' is not finite"
                         ARGS --thickness inf)
    glint_cli_usage_test(NAME ${sample}_thickness_zero TARGET ${p} EXPECT "--thickness: '0' is out of range"
                         ARGS --thickness 0)
    glint_cli_usage_test(NAME ${sample}_thickness_garbage TARGET ${p} EXPECT "--thickness: '0.01x' is not a number"
                         ARGS --thickness 0.01x)
    glint_cli_usage_test(NAME ${sample}_metallic_negative TARGET ${p}
                         EXPECT "--reflective-metallic: '-0.1' is out of range" ARGS --reflective-metallic -0.1)
    glint_cli_usage_test(NAME ${sample}_roughness_nan TARGET ${p} EXPECT "--reflective-roughness: 'nan' is not finite"
                         ARGS --reflective-roughness nan)
    glint_cli_usage_test(NAME ${sample}_unknown_tracer TARGET ${p} EXPECT "--ssr: unknown tracer 'bogus'"
                         ARGS --ssr bogus)
    glint_cli_usage_test(NAME ${sample}_unknown_view TARGET ${p} EXPECT "--view: unknown view 'bogus'"
                         ARGS --view bogus)
    glint_cli_usage_test(NAME ${sample}_compare_without_ssr TARGET ${p} EXPECT "--compare: needs SSR on"
                         ARGS --ssr off --compare)
    glint_cli_usage_test(NAME ${sample}_glossy_view_without_glossy TARGET ${p} EXPECT "--view: denoised needs --glossy"
                         ARGS --view denoised)
    glint_cli_usage_test(NAME ${sample}_glossy_without_ssr TARGET ${p} EXPECT "--glossy: needs SSR on"
                         ARGS --ssr off --glossy)
    glint_cli_usage_test(NAME ${sample}_half_resolution_without_ssr TARGET ${p}
                         EXPECT "--half-resolution: needs SSR on" ARGS --ssr off --half-resolution)
    glint_cli_usage_test(NAME ${sample}_unknown_camera_path TARGET ${p}
                         EXPECT "--camera-path: unknown path 'spiral'" ARGS --camera-path spiral)
    glint_cli_usage_test(NAME ${sample}_missing_scene TARGET ${p}
                         EXPECT "--scene: no such file '/nonexistent/scene.gltf'" ARGS --scene /nonexistent/scene.gltf)
    glint_cli_usage_test(NAME ${sample}_scene_is_folder TARGET ${p} EXPECT "--scene: '/tmp' is not a regular file"
                         ARGS --scene /tmp)
    glint_cli_usage_test(NAME ${sample}_out_folder_missing TARGET ${p}
                         EXPECT "--out: cannot write '/nonexistent/x.png': folder '/nonexistent' does not exist"
                         ARGS --out /nonexistent/x.png)
    glint_cli_usage_test(NAME ${sample}_out_is_folder TARGET ${p} EXPECT "--out: '${glint_cli_out}' is a directory"
                         ARGS --out ${glint_cli_out})
    glint_cli_usage_test(NAME ${sample}_dot_folder_missing TARGET ${p} EXPECT "--dot: cannot write '/nonexistent/g.dot'"
                         NO_FILE ${png} ARGS --dot /nonexistent/g.dot --out ${png})
    glint_cli_usage_test(NAME ${sample}_json_folder_missing TARGET ${p}
                         EXPECT "--json: cannot write '/nonexistent/g.json'" ARGS --json /nonexistent/g.json)
    glint_cli_usage_test(NAME ${sample}_missing_environment TARGET ${p}
                         EXPECT "--environment: no such file '/nonexistent/sky.hdr'" ARGS --environment /nonexistent/sky.hdr)
    # A file that exists but is not a Radiance .hdr: a runtime error (exit 1) naming the file.
    add_test(NAME cli_${sample}_bad_environment_file
             COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1
                     "-DEXPECT_REGEX=${p}: error: environment '.*temple_deferred.png': is not a Radiance .hdr file" -P
                     ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:${p}> --environment
                     ${PROJECT_SOURCE_DIR}/tests/golden/temple_deferred.png --size 32x18 --out ${png})
    set_tests_properties(cli_${sample}_bad_environment_file PROPERTIES TIMEOUT 120)
    # scripts/make-environment.py's sunset renders (validation on: a layer message is exit 3).
    add_test(NAME cli_${sample}_renders_with_environment
             COMMAND ${p} --environment ${glint_cli_out}/sunset.hdr --size 64x36 --out ${glint_cli_out}/${sample}-sunset.png)
    set_tests_properties(cli_${sample}_renders_with_environment PROPERTIES TIMEOUT 120
      FIXTURES_REQUIRED glint_sunset_hdr PASS_REGULAR_EXPRESSION "environment: .*sunset.hdr \\(128x64\\).*wrote ")
    add_test(NAME cli_${sample}_help_lists_exit_codes COMMAND ${p} --help)
    set_tests_properties(cli_${sample}_help_lists_exit_codes PROPERTIES
      PASS_REGULAR_EXPRESSION "Exit codes:.*0  ok.*1  runtime or scene error.*2  usage error.*3  the Vulkan validation")
  endforeach()

  # glint-host (samples/host): its own options, the same exit codes; --validation must not
  # create an instance before a usage error.
  set(png "${glint_cli_out}/host-not-written.png")
  glint_cli_usage_test(NAME host_unknown_option TARGET glint-host EXPECT "usage error: .*--bogus" ARGS --bogus)
  glint_cli_usage_test(NAME host_missing_value TARGET glint-host EXPECT "usage error: --size" ARGS --size)
  glint_cli_usage_test(NAME host_size_zero TARGET glint-host EXPECT "--size: '0x10' is out of range"
                       ARGS --validation --size 0x10)
  glint_cli_usage_test(NAME host_size_overflow TARGET glint-host EXPECT "--size: '99999999999999999999x10' is out of range"
                       NO_FILE ${png} ARGS --size 99999999999999999999x10 --out ${png})
  glint_cli_usage_test(NAME host_frames_zero TARGET glint-host EXPECT "--frames: '0' is out of range" ARGS --frames 0)
  glint_cli_usage_test(NAME host_frames_not_integer TARGET glint-host EXPECT "--frames: '1e12' is not an integer"
                       ARGS --frames 1e12)
  glint_cli_usage_test(NAME host_unknown_tracer TARGET glint-host EXPECT "--ssr/--tracer: unknown tracer 'bogus'"
                       NO_FILE ${png} ARGS --validation --tracer bogus --out ${png})
  glint_cli_usage_test(NAME host_unknown_depth TARGET glint-host EXPECT "--depth: unknown depth format 'd16'"
                       ARGS --validation --depth d16)
  glint_cli_usage_test(NAME host_camera_garbage TARGET glint-host EXPECT "--camera: must be x,y,z:tx,ty,tz"
                       ARGS --camera 1,2,3)
  glint_cli_usage_test(NAME host_camera_on_target TARGET glint-host EXPECT "--camera: must be x,y,z:tx,ty,tz"
                       ARGS --camera 1,2,3:1,2,3)
  glint_cli_usage_test(NAME host_out_folder_missing TARGET glint-host
                       EXPECT "--out: cannot write '/nonexistent/x.png': folder '/nonexistent' does not exist"
                       ARGS --out /nonexistent/x.png)
  # --validation without the layer is a runtime error (exit 1) naming the layer and its package.
  add_test(NAME cli_host_validation_without_layer
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1
                   "-DEXPECT_REGEX=glint-host: error: --validation: VK_LAYER_KHRONOS_validation is not installed"
                   -DNO_FILE=${png} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:glint-host>
                   --validation --size 32x18 --out ${png})
  set_tests_properties(cli_host_validation_without_layer PROPERTIES
    ENVIRONMENT "VK_LAYER_PATH=${glint_cli_out}/no-layers" TIMEOUT 60)
  add_test(NAME cli_host_help_lists_exit_codes COMMAND glint-host --help)
  set_tests_properties(cli_host_help_lists_exit_codes PROPERTIES
    PASS_REGULAR_EXPRESSION "Exit codes:.*0  ok.*1  runtime or scene error.*2  usage error.*3  the Vulkan validation")
endif()

if(GLINT_BUILD_TOOLS)
  set(json "${glint_cli_out}/bench-not-written.json")
  glint_cli_usage_test(NAME bench_unknown_option TARGET glint-bench EXPECT "usage error: .*--bogus" ARGS --bogus)
  glint_cli_usage_test(NAME bench_unknown_glossy TARGET glint-bench EXPECT "--glossy: unknown value 'maybe'"
                       ARGS --glossy off,maybe)
  glint_cli_usage_test(NAME bench_iterations_exponent TARGET glint-bench EXPECT "--iterations: '1e12' is not an integer"
                       NO_FILE ${json} ARGS --iterations 1e12 --json ${json})
  glint_cli_usage_test(NAME bench_iterations_overflow TARGET glint-bench
                       EXPECT "--iterations: '99999999999' is out of range" ARGS --iterations 2000,99999999999)
  glint_cli_usage_test(NAME bench_sizes_wrap TARGET glint-bench EXPECT "--sizes: '4294967300x4' is out of range"
                       ARGS --sizes 4294967300x4)
  glint_cli_usage_test(NAME bench_sizes_too_small TARGET glint-bench EXPECT "--sizes: '2x2' is out of range"
                       ARGS --sizes 64x36,2x2)
  glint_cli_usage_test(NAME bench_sizes_empty_item TARGET glint-bench EXPECT "--sizes: '64x36,' has an empty item"
                       ARGS --sizes 64x36,)
  glint_cli_usage_test(NAME bench_workgroup_too_large TARGET glint-bench
                       EXPECT "--workgroups: '64x64' has more than 1024 threads" ARGS --workgroups 64x64)
  glint_cli_usage_test(NAME bench_hiz_start_range TARGET glint-bench EXPECT "--hiz-start: '16' is out of range"
                       ARGS --hiz-start 16)
  glint_cli_usage_test(NAME bench_warmup_negative TARGET glint-bench EXPECT "--warmup: '-1' is not an integer"
                       ARGS --warmup -1)
  glint_cli_usage_test(NAME bench_frames_zero TARGET glint-bench EXPECT "--frames: '0' is out of range" ARGS --frames 0)
  glint_cli_usage_test(NAME bench_variant_unknown_key TARGET glint-bench
                       EXPECT "--ssr-variants: unknown key 'bogus'" ARGS --ssr-variants default,bogus=1)
  glint_cli_usage_test(NAME bench_variant_batch_three TARGET glint-bench
                       EXPECT "--ssr-variants: batch=3: the batch is 2 or 4" ARGS --ssr-variants batch=3)
  glint_cli_usage_test(NAME bench_variant_thickness_unknown TARGET glint-bench
                       EXPECT "--ssr-variants: thickness=wide: expected view or clip"
                       ARGS --ssr-variants crossing=off+thickness=wide)
  glint_cli_usage_test(NAME bench_variant_not_key_value TARGET glint-bench
                       EXPECT "--ssr-variants: 'tiles' is not key=value" ARGS --ssr-variants tiles)
  glint_cli_usage_test(NAME bench_unknown_tracer TARGET glint-bench EXPECT "--tracers: unknown tracer 'bogus'"
                       ARGS --tracers linear-v2,bogus)
  glint_cli_usage_test(NAME bench_unknown_pipeline TARGET glint-bench EXPECT "--pipeline: 'sideways' is not deferred"
                       ARGS --pipeline sideways)
  glint_cli_usage_test(NAME bench_missing_scene TARGET glint-bench EXPECT "--scene: no such file '/nonexistent/s.glb'"
                       ARGS --scene /nonexistent/s.glb)
  glint_cli_usage_test(NAME bench_missing_environment TARGET glint-bench
                       EXPECT "--environment: no such file '/nonexistent/sky.hdr'" ARGS --environment /nonexistent/sky.hdr)
  add_test(NAME cli_bench_runs_with_environment
           COMMAND glint-bench --environment ${glint_cli_out}/sunset.hdr --sizes 32x18 --warmup 0 --frames 1)
  set_tests_properties(cli_bench_runs_with_environment PROPERTIES TIMEOUT 120
    FIXTURES_REQUIRED glint_sunset_hdr PASS_REGULAR_EXPRESSION "scene: temple, environment .*sunset.hdr")
  glint_cli_usage_test(NAME bench_json_folder_missing TARGET glint-bench
                       EXPECT "--json: cannot write '/nonexistent/r.json'" ARGS --json /nonexistent/r.json)
  glint_cli_usage_test(NAME bench_markdown_folder_missing TARGET glint-bench
                       EXPECT "--markdown: cannot write '/nonexistent/r.md'" ARGS --markdown /nonexistent/r.md)
  add_test(NAME cli_bench_help_lists_exit_codes COMMAND glint-bench --help)
  set_tests_properties(cli_bench_help_lists_exit_codes PROPERTIES
    PASS_REGULAR_EXPRESSION "Exit codes:.*2  usage error.*3  the Vulkan validation")

  set(golden "${PROJECT_SOURCE_DIR}/tests/golden/temple_ssr_deferred.png")
  set(diff "${glint_cli_out}/imgdiff-not-written.png")
  glint_cli_usage_test(NAME imgdiff_unknown_option TARGET glint-imgdiff EXPECT "usage error: .*--bogus"
                       ARGS ${golden} ${golden} --bogus)
  glint_cli_usage_test(NAME imgdiff_missing_positional TARGET glint-imgdiff EXPECT "usage error: expected is required"
                       ARGS ${golden})
  glint_cli_usage_test(NAME imgdiff_negative_tolerance TARGET glint-imgdiff EXPECT "--tolerance: '-1' is out of range"
                       NO_FILE ${diff} ARGS ${golden} ${golden} --tolerance -1 --diff ${diff})
  glint_cli_usage_test(NAME imgdiff_tolerance_range TARGET glint-imgdiff EXPECT "--tolerance: '256' is out of range"
                       ARGS ${golden} ${golden} --tolerance 256)
  glint_cli_usage_test(NAME imgdiff_max_failing_nan TARGET glint-imgdiff EXPECT "--max-failing: 'nan' is not finite"
                       ARGS ${golden} ${golden} --max-failing nan)
  glint_cli_usage_test(NAME imgdiff_max_failing_negative TARGET glint-imgdiff
                       EXPECT "--max-failing: '-0.5' is out of range" ARGS ${golden} ${golden} --max-failing -0.5)
  glint_cli_usage_test(NAME imgdiff_missing_input TARGET glint-imgdiff EXPECT "actual: no such file '/nonexistent/a.png'"
                       ARGS /nonexistent/a.png ${golden})
  glint_cli_usage_test(NAME imgdiff_diff_folder_missing TARGET glint-imgdiff
                       EXPECT "--diff: cannot write '/nonexistent/d.png'" ARGS ${golden} ${golden} --diff /nonexistent/d.png)
  add_test(NAME cli_imgdiff_help_lists_exit_codes COMMAND glint-imgdiff --help)
  set_tests_properties(cli_imgdiff_help_lists_exit_codes PROPERTIES
    PASS_REGULAR_EXPRESSION "Exit codes:.*1  the images differ.*2  usage error")
  add_test(NAME cli_imgdiff_same_image_matches COMMAND glint-imgdiff ${golden} ${golden})
  # Images of different sizes: exit 1, and the message gives both sizes.
  add_test(NAME cli_imgdiff_sizes_differ
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=image sizes differ: actual 320x180, expected 640x360"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:glint-imgdiff> ${golden}
                   ${PROJECT_SOURCE_DIR}/docs/images/environment-sunset.png)
  set_tests_properties(cli_imgdiff_sizes_differ PROPERTIES TIMEOUT 60)
endif()

# glint-graph-bench (Google Benchmark's flags): an unknown flag is a usage error too.
if(TARGET glint-graph-bench)
  glint_cli_usage_test(NAME graph_bench_unknown_option TARGET glint-graph-bench
                       EXPECT "unrecognized command-line flag: --bogus" ARGS --bogus)
endif()

# glint-ceiling (tools/ceiling): usage errors exit 2 before any device.
if(TARGET glint-ceiling)
  set(json "${glint_cli_out}/ceiling-not-written.json")
  glint_cli_usage_test(NAME ceiling_unknown_option TARGET glint-ceiling EXPECT "usage error: .*--bogus" ARGS --bogus)
  glint_cli_usage_test(NAME ceiling_size_zero TARGET glint-ceiling EXPECT "--size: '0x1' is out of range"
                       NO_FILE ${json} ARGS --size 0x1 --json ${json})
  glint_cli_usage_test(NAME ceiling_steps_not_integer TARGET glint-ceiling EXPECT "--steps: '1e9' is not an integer"
                       ARGS --steps 1e9)
  glint_cli_usage_test(NAME ceiling_json_folder_missing TARGET glint-ceiling
                       EXPECT "--json: cannot write '/nonexistent/c.json'" ARGS --json /nonexistent/c.json)
  add_test(NAME cli_ceiling_help_lists_exit_codes COMMAND glint-ceiling --help)
  set_tests_properties(cli_ceiling_help_lists_exit_codes PROPERTIES
    PASS_REGULAR_EXPRESSION "Exit codes:.*0  ok.*1  runtime or scene error.*2  usage error.*3  the Vulkan validation")
endif()

# glint-view (samples/view, when GLFW and Dear ImGui are installed): the samples' exit codes,
# usage errors before any window or device (CLI11's own codes, 104-114, were returned before).
if(TARGET glint-view)
  set(p glint-view)
  set(shot "${glint_cli_out}/view-not-written.png")
  glint_cli_usage_test(NAME view_unknown_option TARGET ${p} EXPECT "glint-view: usage error: .*--bogus" ARGS --bogus)
  glint_cli_usage_test(NAME view_missing_value TARGET ${p} EXPECT "glint-view: usage error: --size" ARGS --size)
  glint_cli_usage_test(NAME view_frames_not_integer TARGET ${p} EXPECT "--frames: '1e12' is not an integer"
                       ARGS --frames 1e12)
  glint_cli_usage_test(NAME view_iterations_not_integer TARGET ${p}
                       EXPECT "--max-iterations: '1e12' is not an integer" ARGS --max-iterations 1e12)
  glint_cli_usage_test(NAME view_edge_fade_nan TARGET ${p} EXPECT "--edge-fade: 'nan' is not finite"
                       NO_FILE ${shot} ARGS --edge-fade nan --frames 1 --screenshot ${shot})
  glint_cli_usage_test(NAME view_missing_scene TARGET ${p}
                       EXPECT "--scene: no such file '/nonexistent/scene.gltf'" ARGS --scene /nonexistent/scene.gltf)
  glint_cli_usage_test(NAME view_screenshot_folder_missing TARGET ${p}
                       EXPECT "--screenshot: cannot write '/nonexistent/x.png': folder '/nonexistent' does not exist"
                       ARGS --frames 1 --screenshot /nonexistent/x.png)
  glint_cli_usage_test(NAME view_dot_folder_missing TARGET ${p} EXPECT "--dot: cannot write '/nonexistent/g.dot'"
                       ARGS --dot /nonexistent/g.dot)
  glint_cli_usage_test(NAME view_screenshot_without_frames TARGET ${p} EXPECT "--screenshot: needs --frames N"
                       ARGS --screenshot ${shot})
  add_test(NAME cli_view_help_lists_exit_codes COMMAND ${p} --help)
  set_tests_properties(cli_view_help_lists_exit_codes PROPERTIES
    PASS_REGULAR_EXPRESSION "Exit codes:.*0  ok.*1  runtime or scene error, or no display.*2  usage error.*3  the Vulkan")
endif()

# glint-reference (tools/reference): usage errors exit 2 before any tracing and write nothing.
if(TARGET glint-reference)
  set(p glint-reference)
  set(base "${glint_cli_out}/reference-not-written")
  glint_cli_usage_test(NAME reference_unknown_option TARGET ${p} EXPECT "usage error: .*--bogus" ARGS --bogus)
  glint_cli_usage_test(NAME reference_unknown_model TARGET ${p} EXPECT "--model: unknown model 'phong' \\(mirror, ggx\\)"
                       NO_FILE ${base}-reflection.png ARGS --model phong --out ${base})
  glint_cli_usage_test(NAME reference_samples_zero TARGET ${p} EXPECT "--samples: '0' is out of range"
                       NO_FILE ${base}-reflection.pfm ARGS --samples 0 --out ${base})
  glint_cli_usage_test(NAME reference_size_garbage TARGET ${p} EXPECT "--size: '64x36abc' is not WxH" ARGS --size 64x36abc)
  glint_cli_usage_test(NAME reference_roughness_nan TARGET ${p} EXPECT "--roughness: 'nan' is not finite"
                       ARGS --roughness nan)
  glint_cli_usage_test(NAME reference_camera_malformed TARGET ${p} EXPECT "--camera: must be x,y,z:tx,ty,tz"
                       ARGS --camera 1,2:3,4,5)
  glint_cli_usage_test(NAME reference_scene_missing TARGET ${p} EXPECT "--scene: no such file '/nonexistent/s.gltf'"
                       ARGS --scene /nonexistent/s.gltf)
  glint_cli_usage_test(NAME reference_out_folder_missing TARGET ${p}
                       EXPECT "--out: cannot write '/nonexistent/r-reflection.png'" ARGS --out /nonexistent/r)
  glint_cli_usage_test(NAME reference_environment_missing TARGET ${p}
                       EXPECT "--environment: no such file '/nonexistent/sky.hdr'" ARGS --environment /nonexistent/sky.hdr)
  add_test(NAME cli_reference_help_lists_exit_codes COMMAND ${p} --help)
  set_tests_properties(cli_reference_help_lists_exit_codes PROPERTIES PASS_REGULAR_EXPRESSION "Exit codes:.*2  usage error")
  # A scene file that is not glTF is a scene error (exit 1) naming the file.
  add_test(NAME cli_reference_bad_scene_file
           COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=glint-reference: error: .*temple_deferred.png" -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake -- $<TARGET_FILE:${p}> --scene
                   ${PROJECT_SOURCE_DIR}/tests/golden/temple_deferred.png --size 16x9 --out ${glint_cli_out}/reference-bad)
  # A tiny run of each model writes every file.
  foreach(model mirror ggx)
    add_test(NAME cli_reference_runs_${model}
             COMMAND ${p} --size 32x18 --model ${model} --samples 4 --threads 2 --camera 3,1.5,6:0,0.8,0
                     --out ${glint_cli_out}/reference-${model})
    set_tests_properties(cli_reference_runs_${model} PROPERTIES
      PASS_REGULAR_EXPRESSION "wrote .*reference-${model}-reflection.pfm.*wrote .*reference-${model}-truth.png")
  endforeach()
  add_test(NAME cli_reference_runs_environment
           COMMAND ${p} --size 32x18 --model ggx --samples 4 --threads 2 --environment ${glint_cli_out}/sunset.hdr
                   --out ${glint_cli_out}/reference-sunset)
  set_tests_properties(cli_reference_runs_environment PROPERTIES FIXTURES_REQUIRED glint_sunset_hdr
    PASS_REGULAR_EXPRESSION "environment: .*sunset.hdr \\(128x64\\).*wrote .*reference-sunset-shaded.pfm")
endif()

glint_pin_test_environment()
