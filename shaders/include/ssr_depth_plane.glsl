// The depth-plane hit test (SsrSettings::depthPlaneTest, issue #10). The depth buffer
// holds one depth per texel, at its centre; a surface that the main view sees at a
// grazing angle (the underside of the temple's entablature, a single pixel row) covers
// a wide range of depths inside that texel, and a ray can cross it on the far side of
// the centre while every sample stays in front of the centre depth. The texel's
// surface is the plane through its centre point with the normal the G-buffer stores;
// a plane's clip-space depth is an affine function of the screen position, so the
// ray (a straight line in texture space) meets it where an affine function of the ray
// parameter changes sign: no iteration, one normal fetch.
// Called only on a candidate (the ray went from in front of a texel to far behind the
// next one, or onto the background), never per step.
#ifndef GLINT_SSR_DEPTH_PLANE_GLSL
#define GLINT_SSR_DEPTH_PLANE_GLSL

#include "ssr_common.glsl"

layout(set = 0, binding = 3) uniform sampler2D normalMaskTexture;

// Specialization constant 14 (SsrSettings::depthPlaneTest).
layout(constant_id = 14) const bool kDepthPlaneTest = true;

// The plane of `texel` (centre depth `depth`) as texture-space depth = dot(p.xy, uv) + p.z;
// false where it cannot be written so (a plane seen exactly edge-on).
bool texelDepthPlane(ivec2 texel, float depth, out vec3 plane) {
    plane = vec3(0.0);
    vec2 centreNdc = (vec2(texel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    vec4 centre = frame.inverseProjection * vec4(centreNdc, depth, 1.0);
    vec3 centreVS = centre.xyz / centre.w;
    vec3 normalVS = (frame.view * vec4(normalize(texelFetch(normalMaskTexture, texel, 0).xyz), 0.0)).xyz;
    // The view-space plane (n, -n.P) in clip space is inverseProjection^T times it:
    // a x + b y + c z + e = 0 over NDC.
    vec4 planeVS = vec4(normalVS, -dot(normalVS, centreVS));
    precise float a = dot(frame.inverseProjection[0], planeVS);
    precise float b = dot(frame.inverseProjection[1], planeVS);
    precise float c = dot(frame.inverseProjection[2], planeVS);
    precise float e = dot(frame.inverseProjection[3], planeVS);
    if (abs(c) < 1e-12)
        return false;
    // NDC x = 2u - 1: depth = -(a (2u - 1) + b (2v - 1) + e) / c.
    plane = vec3(-2.0 * a / c, -2.0 * b / c, (a + b - e) / c);
    return true;
}

// Where the segment from `front` to `back` (texture space, one texel long) goes behind
// the plane of `texel`, if it does so inside that texel, going from in front to behind.
bool crossesTexelPlane(vec3 front, vec3 back, ivec2 texel, float depth, out vec3 crossing) {
    crossing = back;
    vec3 plane;
    if (!kDepthPlaneTest || depth >= 1.0 || !texelDepthPlane(texel, depth, plane))
        return false;
    precise float before = front.z - (dot(plane.xy, front.xy) + plane.z);
    precise float after = back.z - (dot(plane.xy, back.xy) + plane.z);
    if (!(before < 0.0 && after >= 0.0))
        return false;
    crossing = mix(front, back, before / (before - after));
    return all(equal(texelOf(crossing.xy), texel));
}

#endif
