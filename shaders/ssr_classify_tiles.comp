#version 460
#extension GL_GOOGLE_include_directive : require
// SSR tile classification: the tile list and indirect arguments for ssr_tiled.comp.
#define SSR_INSTRUMENTED 0
#include "ssr_classify_main.glsl"
