#version 460
#extension GL_GOOGLE_include_directive : require
// SSR upsample that also brings the hit buffer to full resolution.
#define SSR_INSTRUMENTED 1
#include "ssr_upsample_main.glsl"
