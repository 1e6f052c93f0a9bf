add_library(glint_sample_common STATIC common/sample_app.cpp common/sample_options.cpp common/camera_option.cpp common/camera_path.cpp)
target_include_directories(glint_sample_common PUBLIC common)
target_link_libraries(glint_sample_common PUBLIC glint::engine glint::passes glint_cli PRIVATE glint_warnings)

add_executable(glint-deferred deferred/main.cpp)
target_link_libraries(glint-deferred PRIVATE glint_sample_common glint_warnings)

add_executable(glint-forward forward/main.cpp)
target_link_libraries(glint-forward PRIVATE glint_sample_common glint_warnings)

# glint-view: the pipelines in a window (GLFW + Dear ImGui), when both are installed.
find_package(glfw3 3.3 QUIET)
find_path(GLINT_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_library(GLINT_IMGUI_LIBRARY imgui)
if(glfw3_FOUND AND GLINT_IMGUI_INCLUDE_DIR AND GLINT_IMGUI_LIBRARY)
  add_subdirectory(view)
else()
  message(STATUS "glint-view skipped: needs libglfw3-dev and libimgui-dev (scripts/install-deps.sh)")
endif()

add_subdirectory(host)
