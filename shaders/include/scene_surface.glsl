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

// The material's roughness, varied per square tile of the world's xz plane (polished
// stone slabs are not equally worn): a hash of the tile picks an offset in
// [-variation, +variation].
float sceneRoughness(vec3 worldPosition) {
    float roughness = draw.params.y;
    if (draw.variation.x > 0.0) {
        vec2 tile = floor(worldPosition.xz / draw.variation.y);
        float h = fract(sin(dot(tile, vec2(12.9898, 78.233))) * 43758.5453);
        roughness += (h * 2.0 - 1.0) * draw.variation.x;
    }
    return clamp(roughness, 0.0, 1.0);
}

// What SSR reads in the normal target's w: the smoothness (1 - roughness) of surfaces
// it may trace, 0 for those it must not (reflection mask 0; background is cleared to 0).
float sceneSmoothnessForSsr(float roughness) {
    return draw.params.z > 0.5 ? max(1.0 - roughness, 1e-3) : 0.0;
}

#endif
