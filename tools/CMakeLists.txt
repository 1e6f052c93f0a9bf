find_package(benchmark REQUIRED)

# Compile-time benchmark of the render graph (no GPU): synthetic graphs of 10, 100, 1000 passes.
add_executable(glint-graph-bench bench/graph_compile_bench.cpp bench/synthetic_graph.cpp)
target_include_directories(glint-graph-bench PRIVATE bench)
target_link_libraries(glint-graph-bench PRIVATE glint::engine benchmark::benchmark glint_warnings)
