#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: tiled dispatch, also writes the hit buffer and step statistics.
#define SSR_INSTRUMENTED 1
#define SSR_TILED 1
#include "ssr_main.glsl"
