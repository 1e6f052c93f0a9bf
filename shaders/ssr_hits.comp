#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: also writes the hit buffer, without the step statistics (their atomics).
#define SSR_INSTRUMENTED 0
#define SSR_HIT_BUFFER 1
#include "ssr_main.glsl"
