#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's background: the environment along each pixel's view ray, drawn
// before the scene (what the deferred lighting pass writes where depth is 1).
#define GLINT_ENVIRONMENT_BINDING 1 // 1, 2, 3: the environment map (environment.glsl)
#include "environment.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outSpecular;

void main() {
    outColor = vec4(environmentRadiance(viewDirectionAt(floor(gl_FragCoord.xy))), 1.0);
    outSpecular = vec4(0.0);
}
