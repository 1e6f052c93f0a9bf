// Material inputs of a scene fragment, shared by the G-buffer and forward passes.
#ifndef GLINT_SCENE_SURFACE_GLSL
#define GLINT_SCENE_SURFACE_GLSL
#include "scene_draw.glsl"

layout(set = 0, binding = 1) uniform sampler2D baseColorTexture;

vec4 sceneBaseColor(vec2 uv) {
    vec4 color = draw.baseColor;
    if (draw.params.w > 0.5)
        color *= texture(baseColorTexture, uv);
    return color;
}

vec3 sceneNormal(vec3 interpolated) {
    vec3 n = normalize(interpolated);
    return gl_FrontFacing ? n : -n; // two-sided: the side the camera sees
}

#endif
