find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)

# Compile-time benchmark of the render graph (no GPU): synthetic graphs of 10 to 10,000 passes,
# with a counting global allocator and perf instruction counts where the kernel allows them.
add_executable(glint-graph-bench bench/graph_compile_bench.cpp bench/synthetic_graph.cpp
                                 bench/counting_allocator.cpp bench/instruction_counter.cpp)
target_include_directories(glint-graph-bench PRIVATE bench)
target_link_libraries(glint-graph-bench PRIVATE glint::engine glint_cli benchmark::benchmark glint_warnings)

# The device's ceiling for SSR-like work (peak ray-fetch rate, bandwidth); glint-bench
# reports against it with --ceiling.
add_library(glint_ceiling_probe STATIC ceiling/ceiling_probe.cpp)
target_include_directories(glint_ceiling_probe PUBLIC ceiling)
target_link_libraries(glint_ceiling_probe PUBLIC glint::engine PRIVATE nlohmann_json::nlohmann_json glint_warnings)
add_executable(glint-ceiling ceiling/glint_ceiling.cpp)
target_link_libraries(glint-ceiling PRIVATE glint_ceiling_probe glint_cli glint_warnings)

# GPU timing of SSR configurations: JSON + Markdown.
add_executable(glint-bench bench/glint_bench.cpp bench/bench_config.cpp bench/bench_grid.cpp bench/bench_runner.cpp
                           bench/bench_report.cpp)
target_link_libraries(glint-bench PRIVATE glint::engine glint::passes glint_cli glint_ceiling_probe nlohmann_json::nlohmann_json
                                          glint_warnings)

# Image comparison, as the image tests do it.
add_executable(glint-imgdiff imgdiff/image_diff.cpp)
target_link_libraries(glint-imgdiff PRIVATE glint::engine glint_cli glint_warnings)

# The ray-traced reference for SSR (Embree 3, CPU): library for the comparison tests,
# and the glint-reference tool.
find_package(embree 3 REQUIRED)
add_library(glint_reference STATIC reference/shading_model.cpp reference/ray_scene.cpp reference/ggx_sampling.cpp
                                   reference/reflection_reference.cpp reference/reference_output.cpp
                                   reference/environment_lighting.cpp)
target_include_directories(glint_reference PUBLIC reference)
target_link_libraries(glint_reference PUBLIC glint::engine embree PRIVATE glint_warnings)
add_executable(glint-reference reference/glint_reference.cpp ${PROJECT_SOURCE_DIR}/samples/common/camera_option.cpp)
target_include_directories(glint-reference PRIVATE ${PROJECT_SOURCE_DIR}/samples/common)
target_link_libraries(glint-reference PRIVATE glint_reference glint_cli glint_warnings)
