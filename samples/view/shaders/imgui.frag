#version 450
// Dear ImGui's colours are sRGB-encoded, and the swapchain image is an sRGB format that
// encodes what the shader writes: decode first so the panel shows the colours ImGui chose.
layout(set = 0, binding = 0) uniform sampler2D fontAtlas;

layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 outColor;

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    vec4 c = color * texture(fontAtlas, uv);
    outColor = vec4(srgbToLinear(c.rgb), c.a);
}
