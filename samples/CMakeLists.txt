add_library(glint_sample_common STATIC common/sample_app.cpp common/sample_options.cpp common/camera_option.cpp)
target_include_directories(glint_sample_common PUBLIC common)
target_link_libraries(glint_sample_common PUBLIC glint::engine glint::passes glint_cli PRIVATE glint_warnings)

add_executable(glint-deferred deferred/main.cpp)
target_link_libraries(glint-deferred PRIVATE glint_sample_common glint_warnings)

add_executable(glint-forward forward/main.cpp)
target_link_libraries(glint-forward PRIVATE glint_sample_common glint_warnings)
