#version 460
// Test shader: copies a texture texel for texel into the color attachment.
layout(set = 0, binding = 0) uniform sampler2D source;
layout(location = 0) out vec4 outColor;

void main() { outColor = texelFetch(source, ivec2(gl_FragCoord.xy), 0); }
