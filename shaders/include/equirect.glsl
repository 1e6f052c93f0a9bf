// The equirectangular (latitude-longitude) mapping of glint's environment maps, y up:
// u = 0.5 looks down -z, u grows toward +x; v = 0 is the zenith, v = 1 the nadir. Shared by
// the shaders that sample an environment map and the compute passes that pre-filter it.
#ifndef GLINT_EQUIRECT_GLSL
#define GLINT_EQUIRECT_GLSL

const float kEquirectPi = 3.14159265359;

vec2 equirectUv(vec3 direction) {
    vec3 d = normalize(direction);
    return vec2(atan(d.x, -d.z) / (2.0 * kEquirectPi) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / kEquirectPi);
}

vec3 equirectDirection(vec2 uv) {
    float phi = (uv.x - 0.5) * 2.0 * kEquirectPi;
    float theta = uv.y * kEquirectPi;
    return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

#endif
