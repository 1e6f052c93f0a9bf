#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: writes the hit buffer, statistics and reflection-only image.
#define SSR_INSTRUMENTED 1
#define SSR_WRITE_REFLECTION 1
#include "ssr_main.glsl"
