# What every glint command line shares: the number/size parser, exit codes, parsing
# with usage errors as exit 2, path checks, and the validation exit code.
find_package(CLI11 REQUIRED)

add_library(glint_cli STATIC number_parse.cpp exit_codes.cpp command_line.cpp run_outcome.cpp)
target_include_directories(glint_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_cli PUBLIC glint::engine CLI11::CLI11 PRIVATE glint_warnings)
