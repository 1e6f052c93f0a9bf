#version 460
// HDR scene color to the 8-bit sRGB output: exposure, then the ACES filmic fit
// (Narkowicz 2015). The sRGB target encodes the result.
layout(set = 0, binding = 0) uniform sampler2D hdrTexture;
layout(push_constant) uniform CompositeParams { float exposure; } params;

layout(location = 0) out vec4 outColor;

vec3 acesFilm(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

void main() {
    vec3 hdr = texelFetch(hdrTexture, ivec2(gl_FragCoord.xy), 0).rgb;
    outColor = vec4(acesFilm(hdr * params.exposure), 1.0);
}
