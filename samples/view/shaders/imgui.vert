#version 450
// Dear ImGui's vertices: pixel positions mapped to clip space by a scale and offset.
layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor;

layout(push_constant) uniform Transform {
    vec2 scale;
    vec2 translate;
} transform;

layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 color;

void main() {
    uv = inUv;
    color = inColor;
    gl_Position = vec4(inPosition * transform.scale + transform.translate, 0.0, 1.0);
}
