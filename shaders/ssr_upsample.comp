#version 460
#extension GL_GOOGLE_include_directive : require
// SSR half-resolution result to full resolution (depth- and normal-aware).
#define SSR_INSTRUMENTED 0
#include "ssr_upsample_main.glsl"
