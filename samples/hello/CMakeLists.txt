add_executable(glint-hello main.cpp)
target_link_libraries(glint-hello PRIVATE glint::engine glint_warnings)
