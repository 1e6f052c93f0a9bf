// Per-draw push constants (mirrors glint::scene::DrawConstants).
#ifndef GLINT_SCENE_DRAW_GLSL
#define GLINT_SCENE_DRAW_GLSL

layout(push_constant) uniform DrawConstants {
    mat4 model;
    vec4 baseColor;
    vec4 params;    // metallic, roughness, reflection mask, has base color texture
    vec4 variation; // roughness variation (+-), its tile size in world units, -, -
} draw;

#endif
