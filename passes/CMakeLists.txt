# One folder per pass; a pass never includes another pass. common/ holds what several
# passes share (formats, scene drawing) and is not a pass.
add_library(glint_passes
  common/depth_input.cpp
  common/environment_map.cpp
  common/scene_frame.cpp
  common/scene_geometry.cpp
  common/ssr_chain.cpp
  composite/composite_pass.cpp
  forward/forward_pass.cpp
  gbuffer/gbuffer_pass.cpp
  hiz/hiz_pass.cpp
  lighting/lighting_pass.cpp
  normal_mask/normal_mask_pass.cpp
  ssr/ssr_camera.cpp
  ssr/ssr_pass.cpp
  ssr/ssr_settings.cpp
  ssr_denoise/ssr_denoise_pass.cpp
  ssr_temporal/ssr_temporal_pass.cpp
  ssr/ssr_tiles.cpp
  ssr/ssr_upsample.cpp
  vignette/vignette_pass.cpp
)
add_library(glint::passes ALIAS glint_passes)
target_include_directories(glint_passes PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
glint_public_headers(glint_passes BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR} HEADERS
  common/depth_input.h common/environment_map.h common/formats.h common/frame_entries.h common/scene_frame.h
  common/scene_geometry.h common/ssr_chain.h
  composite/composite_pass.h forward/forward_pass.h gbuffer/gbuffer_pass.h hiz/hiz_pass.h
  lighting/lighting_pass.h normal_mask/normal_mask_pass.h
  ssr/ssr_camera.h ssr/ssr_pass.h ssr/ssr_settings.h ssr/ssr_tiles.h ssr/ssr_upsample.h
  ssr_denoise/ssr_denoise_pass.h ssr_temporal/ssr_temporal_pass.h vignette/vignette_pass.h)
set_target_properties(glint_passes PROPERTIES EXPORT_NAME passes)
target_link_libraries(glint_passes PUBLIC glint::engine PRIVATE glint_warnings)
install(TARGETS glint_passes EXPORT glintTargets ARCHIVE DESTINATION lib)
