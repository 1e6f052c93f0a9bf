#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: also writes the hit buffer and step statistics.
#define SSR_INSTRUMENTED 1
#include "ssr_main.glsl"
