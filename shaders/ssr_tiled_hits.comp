#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: tiled dispatch, also writes the hit buffer, without the step statistics.
#define SSR_INSTRUMENTED 0
#define SSR_HIT_BUFFER 1
#define SSR_TILED 1
#include "ssr_main.glsl"
