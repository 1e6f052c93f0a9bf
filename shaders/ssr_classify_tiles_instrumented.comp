#version 460
#extension GL_GOOGLE_include_directive : require
// SSR tile classification for ssr_tiled_instrumented.comp (also writes the hit buffer).
#define SSR_INSTRUMENTED 1
#include "ssr_classify_main.glsl"
