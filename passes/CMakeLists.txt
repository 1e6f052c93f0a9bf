# One folder per pass; a pass never includes another pass. common/ holds what several
# passes share (formats, scene drawing) and is not a pass.
add_library(glint_passes
  common/depth_input.cpp
  common/scene_frame.cpp
  common/scene_geometry.cpp
  composite/composite_pass.cpp
  forward/forward_pass.cpp
  gbuffer/gbuffer_pass.cpp
  hiz/hiz_pass.cpp
  lighting/lighting_pass.cpp
  normal_mask/normal_mask_pass.cpp
  ssr/ssr_camera.cpp
  ssr/ssr_pass.cpp
  ssr/ssr_settings.cpp
)
add_library(glint::passes ALIAS glint_passes)
target_include_directories(glint_passes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_passes PUBLIC glint::engine PRIVATE glint_warnings)
