#version 460
#extension GL_GOOGLE_include_directive : require
// Screen-space reflections, one thread per pixel. Inputs: scene color, depth and world
// normal + reflection mask, whichever pipeline made them. Output: scene color plus the
// reflection color on reflective pixels, the input color bit for bit elsewhere.
// The tracer is a specialization constant; what is written besides the color is
// chosen by the variant file (ssr_instrumented.comp, ssr_reflection.comp, ...).
#define SSR_INSTRUMENTED 0
#define SSR_WRITE_REFLECTION 0
#include "ssr_main.glsl"
