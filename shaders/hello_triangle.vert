#version 460
// A triangle generated from gl_VertexIndex, so the hello sample needs no vertex buffer.
layout(location = 0) out vec3 outColor;

const vec2 kPositions[3] = vec2[](vec2(0.0, -0.7), vec2(0.7, 0.6), vec2(-0.7, 0.6));
const vec3 kColors[3] = vec3[](vec3(1, 0.2, 0.1), vec3(0.1, 1, 0.2), vec3(0.2, 0.3, 1));

void main() {
    gl_Position = vec4(kPositions[gl_VertexIndex], 0.0, 1.0);
    outColor = kColors[gl_VertexIndex];
}
