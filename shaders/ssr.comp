#version 460
#extension GL_GOOGLE_include_directive : require
// Screen-space reflections, one thread per pixel. Inputs: scene color, depth and world
// normal + smoothness, whichever pipeline made them. Output: the reflection image
// (colour + confidence) that ssr_composite.comp blends into the scene colour.
// The tracer is a specialization constant; ssr_instrumented.comp also writes the hit
// buffer and statistics.
#define SSR_INSTRUMENTED 0
#include "ssr_main.glsl"
