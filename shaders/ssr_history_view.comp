#version 460
// SSR history-confidence view: how many frames each glossy pixel's reflection averages,
// grey from black (2 frames) to white (maxHistory frames); red where this frame rejected
// the history (disocclusion, a cut or a clamp that discarded it: 1 frame); mirrors and
// untraced pixels dark blue.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D infoTexture; // frames, moments, view distance
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D outputImage;

layout(push_constant) uniform ViewParams {
    float maxHistory;
} params;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(outputImage))))
        return;
    float frames = texelFetch(infoTexture, pixel, 0).x;
    vec3 color = frames <= 0.0   ? vec3(0.0, 0.0, 0.08)
                 : frames < 1.5 ? vec3(0.9, 0.1, 0.1)
                                : vec3(clamp((frames - 1.0) / max(params.maxHistory - 1.0, 1.0), 0.0, 1.0));
    imageStore(outputImage, pixel, vec4(color, 1.0));
}
