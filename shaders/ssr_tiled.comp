#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: one workgroup per tile listed by ssr_classify_tiles.comp.
#define SSR_INSTRUMENTED 0
#define SSR_TILED 1
#include "ssr_main.glsl"
