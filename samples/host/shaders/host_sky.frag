#version 460
#extension GL_GOOGLE_include_directive : require
// glint-host's background: glint's environment along each pixel's view ray (what
// glint-forward's sky.frag draws; the host binds no environment map, so it is the
// procedural sky), no specular weight, and normal + smoothness 0 so SSR leaves these
// pixels untouched.
#include "environment.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outSpecular;
layout(location = 2) out vec4 outNormalMask;

void main() {
    outColor = vec4(environmentRadiance(viewDirectionAt(floor(gl_FragCoord.xy))), 1.0);
    outSpecular = vec4(0.0);
    outNormalMask = vec4(0.0);
}
