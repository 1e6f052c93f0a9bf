// The SSR camera (mirrors glint::passes::SsrCameraUniforms, std140). Always the standard
// depth convention: the SSR pass converts reversed-Z input before tracing.
#ifndef GLINT_SSR_CAMERA_GLSL
#define GLINT_SSR_CAMERA_GLSL

layout(set = 0, binding = 0, std140) uniform SsrCamera {
    mat4 view;
    mat4 projection;
    mat4 inverseProjection;
    vec4 viewport; // width, height, 1/width, 1/height
} frame;

#endif
