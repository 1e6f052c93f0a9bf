// Per-frame constants (mirrors engine/scene/frame_uniforms.h, std140).
#ifndef GLINT_FRAME_UNIFORMS_GLSL
#define GLINT_FRAME_UNIFORMS_GLSL

layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view;
    mat4 projection;
    mat4 viewProjection;
    mat4 inverseViewProjection;
    mat4 inverseProjection;
    vec4 cameraPosition;
    vec4 lightDirection;
    vec4 lightColor;
    vec4 ambient;
    vec4 background;
    vec4 viewport;
} frame;

#endif
