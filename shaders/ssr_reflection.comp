#version 460
#extension GL_GOOGLE_include_directive : require
// SSR variant: also writes the reflection-only image.
#define SSR_INSTRUMENTED 0
#define SSR_WRITE_REFLECTION 1
#include "ssr_main.glsl"
